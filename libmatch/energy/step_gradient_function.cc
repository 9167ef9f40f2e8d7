#include "libmatch/energy/step_gradient_function.h"

#include <ceres/jet.h>

#include <cmath>

#include "libmatch/energy/dirichlet.h"
#include "libmatch/energy/step_terms.h"

namespace libmatch {
namespace {

constexpr int kTriangleChunk = 256;
constexpr int kHingeChunk = 256;
constexpr int kReverseChunk = 512;
constexpr int kVertexChunk = 512;

int NumChunks(size_t n, int chunk) { return static_cast<int>((n + chunk - 1) / chunk); }

// Every per-triangle term at y (the triangle's 9 coordinates): α W_mem or α E_D, and the fold
// penalty when it is on; residual forms count as ½‖r‖².
template <typename T>
T TriangleEnergy(const internal::StepTerms& t, size_t e, const T* y) {
  const ElasticParams& p = t.elastic;
  T value(0.0);
  if (t.harmonic) {
    T r[DirichletResidual::kNumResiduals];
    DirichletResidual(t.membrane[e], p.alpha)(y, y + 3, y + 6, r);
    for (const T& v : r) value += 0.5 * v * v;
  } else {
    MembraneEnergy(t.membrane[e], p.mu, p.lambda, p.epsilon, p.alpha)(y, &value);
  }
  if (!t.fold_normals.empty()) {
    const T r = internal::FoldResidual(t, e, y, y + 3, y + 6);
    value += 0.5 * r * r;
  }
  return value;
}

}  // namespace

StepGradientFunction::StepGradientFunction(const DeformationStep& step, int threads)
    : terms_(std::make_unique<internal::StepTerms>(step)),
      num_vertices_(terms_->num_vertices),
      threads_(threads) {
  const internal::StepTerms& t = *terms_;
  hinge_offset_ = 9 * static_cast<int>(t.triangles.size());
  reverse_offset_ = hinge_offset_ + 12 * static_cast<int>(t.hinges.size());
  slots_.assign(reverse_offset_ + 3 * t.reverse.size(), 0.0);

  // Incidences in element order (triangles, hinges, reverse rows) — the fixed summation order.
  std::vector<int> count(num_vertices_ + 1, 0);
  for (const auto& v : t.triangles) for (int k : v) ++count[k + 1];
  for (const auto& v : t.hinges) for (int k : v) ++count[k + 1];
  for (const auto& row : t.reverse) for (int k : row.vertices) ++count[k + 1];
  incidence_start_.assign(num_vertices_ + 1, 0);
  for (int i = 0; i < num_vertices_; ++i) incidence_start_[i + 1] = incidence_start_[i] + count[i + 1];
  incidence_offset_.resize(incidence_start_.back());
  incidence_coefficient_.resize(incidence_start_.back());
  std::vector<int> fill(incidence_start_.begin(), incidence_start_.end() - 1);
  auto add = [&](int vertex, int offset, double coefficient) {
    incidence_offset_[fill[vertex]] = offset;
    incidence_coefficient_[fill[vertex]++] = coefficient;
  };
  for (size_t e = 0; e < t.triangles.size(); ++e)
    for (int k = 0; k < 3; ++k) add(t.triangles[e][k], static_cast<int>(9 * e + 3 * k), 1.0);
  for (size_t e = 0; e < t.hinges.size(); ++e)
    for (int k = 0; k < 4; ++k) add(t.hinges[e][k], hinge_offset_ + static_cast<int>(12 * e + 3 * k), 1.0);
  for (size_t e = 0; e < t.reverse.size(); ++e)
    for (int k = 0; k < 3; ++k)
      add(t.reverse[e].vertices[k], reverse_offset_ + static_cast<int>(3 * e), t.reverse[e].bary[k]);

  admissible_ = internal::AdmissibleMask(t, step.rest->V().data());
  chunk_energy_.assign(NumChunks(t.triangles.size(), kTriangleChunk) +
                           NumChunks(t.hinges.size(), kHingeChunk) +
                           NumChunks(t.reverse.size(), kReverseChunk) +
                           NumChunks(num_vertices_, kVertexChunk),
                       0.0);
}

StepGradientFunction::~StepGradientFunction() = default;

bool StepGradientFunction::RefreshAdmissible(const double* y) {
  std::vector<char> mask = internal::AdmissibleMask(*terms_, y);
  const bool changed = mask != admissible_;
  admissible_.swap(mask);
  return changed;
}

bool StepGradientFunction::Evaluate(const double* y, double* cost, double* gradient) const {
  const internal::StepTerms& t = *terms_;
  const ElasticParams& p = t.elastic;
  const bool want_gradient = gradient != nullptr;
  const int triangle_chunks = NumChunks(t.triangles.size(), kTriangleChunk);
  // (with η = 0 the hinge slots keep their initial zeros)
  const int hinge_chunks = t.has_bending() ? NumChunks(t.hinges.size(), kHingeChunk) : 0;
  const int reverse_chunks = NumChunks(t.reverse.size(), kReverseChunk);
  const int vertex_chunks = NumChunks(num_vertices_, kVertexChunk);

  auto triangle_chunk = [&](int c) {
    using Jet = ceres::Jet<double, 9>;
    const size_t end = std::min(t.triangles.size(), size_t(c + 1) * kTriangleChunk);
    double sum = 0.0;
    for (size_t e = size_t(c) * kTriangleChunk; e < end; ++e) {
      const auto& v = t.triangles[e];
      if (want_gradient) {
        Jet yj[9];
        for (int k = 0; k < 3; ++k)
          for (int d = 0; d < 3; ++d) yj[3 * k + d] = Jet(y[3 * v[k] + d], 3 * k + d);
        const Jet value = TriangleEnergy(t, e, yj);
        sum += value.a;
        for (int i = 0; i < 9; ++i) slots_[9 * e + i] = value.v[i];
      } else {
        double yd[9];
        for (int k = 0; k < 3; ++k)
          for (int d = 0; d < 3; ++d) yd[3 * k + d] = y[3 * v[k] + d];
        sum += TriangleEnergy(t, e, yd);
      }
    }
    chunk_energy_[c] = sum;
  };

  std::vector<char> chunk_failed(hinge_chunks, 0);
  auto hinge_chunk = [&](int c) {
    using Jet = ceres::Jet<double, 12>;
    const size_t end = std::min(t.hinges.size(), size_t(c + 1) * kHingeChunk);
    double sum = 0.0;
    const bool shells = p.bending == BendingModel::kDiscreteShells;
    for (size_t e = size_t(c) * kHingeChunk; e < end; ++e) {
      const auto& v = t.hinges[e];
      if (want_gradient) {
        Jet yj[4][3];
        for (int k = 0; k < 4; ++k)
          for (int d = 0; d < 3; ++d) yj[k][d] = Jet(y[3 * v[k] + d], 3 * k + d);
        Jet r;
        const char* flag = &admissible_[e];
        const bool ok =
            shells ? DiscreteShellsBendingResidual(t.bending[e], p.eta, flag)(yj[0], yj[1], yj[2], yj[3], &r)
                   : CosineBendingResidual(t.bending[e], p.eta, flag)(yj[0], yj[1], yj[2], yj[3], &r);
        if (!ok) chunk_failed[c] = 1;
        sum += 0.5 * r.a * r.a;
        double* out = &slots_[hinge_offset_ + 12 * e];
        for (int i = 0; i < 12; ++i) out[i] = r.a * r.v[i];
      } else {
        double r;
        const double *a = y + 3 * v[0], *b = y + 3 * v[1], *o0 = y + 3 * v[2], *o1 = y + 3 * v[3];
        const char* flag = &admissible_[e];
        const bool ok = shells ? DiscreteShellsBendingResidual(t.bending[e], p.eta, flag)(a, b, o0, o1, &r)
                               : CosineBendingResidual(t.bending[e], p.eta, flag)(a, b, o0, o1, &r);
        if (!ok) chunk_failed[c] = 1;
        sum += 0.5 * r * r;
      }
    }
    chunk_energy_[triangle_chunks + c] = sum;
  };

  auto reverse_chunk = [&](int c) {
    const size_t end = std::min(t.reverse.size(), size_t(c + 1) * kReverseChunk);
    double sum = 0.0;
    for (size_t e = size_t(c) * kReverseChunk; e < end; ++e) {
      const internal::ReverseRow& row = t.reverse[e];
      for (int d = 0; d < 3; ++d) {
        const double diff = row.bary[0] * y[3 * row.vertices[0] + d] +
                            row.bary[1] * y[3 * row.vertices[1] + d] +
                            row.bary[2] * y[3 * row.vertices[2] + d] - row.target[d];
        sum += row.weight * diff * diff;
        slots_[reverse_offset_ + 3 * e + d] = 2.0 * row.weight * diff;
      }
    }
    chunk_energy_[triangle_chunks + hinge_chunks + c] = sum;
  };

  internal::ParallelFor(triangle_chunks + hinge_chunks + reverse_chunks, threads_, [&](int task) {
    if (task < triangle_chunks) {
      triangle_chunk(task);
    } else if (task < triangle_chunks + hinge_chunks) {
      hinge_chunk(task - triangle_chunks);
    } else {
      reverse_chunk(task - triangle_chunks - hinge_chunks);
    }
  });

  // Per vertex: the mismatch term and (with a gradient) the gather of the incident slots.
  const int vertex_base = triangle_chunks + hinge_chunks + reverse_chunks;
  const bool has_mismatch = !t.mismatch_weight.empty();
  internal::ParallelFor(vertex_chunks, threads_, [&](int c) {
    const int end = std::min(num_vertices_, (c + 1) * kVertexChunk);
    double sum = 0.0;
    for (int i = c * kVertexChunk; i < end; ++i) {
      double g[3] = {0.0, 0.0, 0.0};
      if (has_mismatch)
        for (int d = 0; d < 3; ++d) {
          const double diff = y[3 * i + d] - t.anchors(i, d);
          sum += t.mismatch_weight[i] * diff * diff;
          g[d] = 2.0 * t.mismatch_weight[i] * diff;
        }
      if (!want_gradient) continue;
      for (int j = incidence_start_[i]; j < incidence_start_[i + 1]; ++j) {
        const double* s = &slots_[incidence_offset_[j]];
        const double w = incidence_coefficient_[j];
        for (int d = 0; d < 3; ++d) g[d] += w * s[d];
      }
      for (int d = 0; d < 3; ++d) gradient[3 * i + d] = g[d];
    }
    chunk_energy_[vertex_base + c] = sum;
  });

  for (char failed : chunk_failed)
    if (failed) return false;
  double total = 0.0;
  for (double e : chunk_energy_) total += e;
  for (size_t k = 0; k < t.landmark_vertices.size(); ++k)  // a few soft anchors, sequentially
    for (int d = 0; d < 3; ++d) {
      const int i = 3 * t.landmark_vertices[k] + d;
      const double diff = y[i] - t.landmark_positions(k, d);
      total += t.landmark_weight * diff * diff;
      if (want_gradient) gradient[i] += 2.0 * t.landmark_weight * diff;
    }
  if (!std::isfinite(total)) return false;
  if (want_gradient)
    for (int i = 0; i < 3 * num_vertices_; ++i)
      if (!std::isfinite(gradient[i])) return false;
  *cost = total;
  return true;
}

}  // namespace libmatch
