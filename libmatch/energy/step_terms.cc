#include "libmatch/energy/step_terms.h"

#include <atomic>
#include <cmath>
#include <thread>

#include "libmatch/energy/dirichlet.h"
#include "libmatch/energy/mismatch.h"
#include "libmatch/energy/reversibility.h"
#include "libmatch/util/error.h"

namespace libmatch::internal {

StepTerms::StepTerms(const TriangleMesh& rest, const ElasticParams& params)
    : num_vertices(rest.num_vertices()), elastic(params), harmonic(params.model == DeformationModel::kHarmonic) {
  const Vertices& X = rest.V();
  const Faces& F = rest.F();
  triangles.reserve(F.rows());
  membrane.reserve(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    triangles.push_back({F(f, 0), F(f, 1), F(f, 2)});
    try {
      membrane.emplace_back(X.row(F(f, 0)).transpose(), X.row(F(f, 1)).transpose(),
                            X.row(F(f, 2)).transpose());
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + ": face " + std::to_string(f));
    }
  }
  hinges.reserve(rest.hinges().size());
  bending.reserve(rest.hinges().size());
  for (const Hinge& h : rest.hinges()) {
    hinges.push_back({h.v0, h.v1, h.opp0, h.opp1});
    bending.emplace_back(X.row(h.v0).transpose(), X.row(h.v1).transpose(),
                         X.row(h.opp0).transpose(), X.row(h.opp1).transpose());
  }
}

StepTerms::StepTerms(const DeformationStep& step) : StepTerms(*step.rest, step.elastic) {
  if (step.beta > 0.0) {
    mismatch_weight.resize(num_vertices);
    const Eigen::VectorXd& mass = step.rest->vertex_mass();
    for (int i = 0; i < num_vertices; ++i) mismatch_weight[i] = step.beta * mass(i);
    anchors = step.anchors;
  }
  if (step.gamma > 0.0) {
    const Faces& F = step.rest->F();
    const SurfaceMap& Q = *step.reverse_map;
    reverse.reserve(Q.size());
    for (int j = 0; j < Q.size(); ++j) {
      const int f = Q[j].face;
      reverse.push_back({{F(f, 0), F(f, 1), F(f, 2)},
                         Q[j].bary,
                         step.reverse_targets.row(j).transpose(),
                         step.gamma * step.reverse_mass(j)});
    }
  }
  if (step.elastic.fold_weight > 0.0)
    for (int f = 0; f < step.fold_normals.rows(); ++f) fold_normals.push_back(step.fold_normals.row(f).transpose());
  if (step.landmark_weight > 0.0) {
    landmark_vertices = step.landmark_vertices;
    landmark_positions = step.landmark_positions;
    landmark_weight = step.landmark_weight;
  }
}

StepEnergies EvaluateTerms(const StepTerms& terms, const double* y) {
  StepEnergies out;
  const ElasticParams& p = terms.elastic;
  double membrane = 0.0;
  for (size_t t = 0; t < terms.triangles.size(); ++t) {
    const auto& v = terms.triangles[t];
    const double yt[9] = {y[3 * v[0]], y[3 * v[0] + 1], y[3 * v[0] + 2],
                          y[3 * v[1]], y[3 * v[1] + 1], y[3 * v[1] + 2],
                          y[3 * v[2]], y[3 * v[2] + 1], y[3 * v[2] + 2]};
    double e = 0.0;
    if (terms.harmonic) {
      double r[DirichletResidual::kNumResiduals];
      DirichletResidual(terms.membrane[t], 1.0)(yt, yt + 3, yt + 6, r);
      for (double v : r) e += 0.5 * v * v;
    } else {
      MembraneEnergy(terms.membrane[t], p.mu, p.lambda, p.epsilon, 1.0)(yt, &e);
    }
    membrane += e;
    if (!terms.fold_normals.empty()) {
      const double r = FoldResidual(terms, t, yt, yt + 3, yt + 6);
      out.fold += 0.5 * r * r;
    }
  }
  for (size_t k = 0; k < terms.landmark_vertices.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      const double diff = y[3 * terms.landmark_vertices[k] + d] - terms.landmark_positions(k, d);
      out.landmarks += terms.landmark_weight * diff * diff;
    }
  double bending = 0.0;
  for (size_t h = 0; h < (terms.harmonic ? 0 : terms.hinges.size()); ++h) {
    const auto& v = terms.hinges[h];
    double r = 0.0;
    const double *a = y + 3 * v[0], *b = y + 3 * v[1], *c = y + 3 * v[2], *d = y + 3 * v[3];
    if (p.bending == BendingModel::kDiscreteShells)
      DiscreteShellsBendingResidual(terms.bending[h], 1.0)(a, b, c, d, &r);
    else
      CosineBendingResidual(terms.bending[h], 1.0)(a, b, c, d, &r);
    bending += 0.5 * r * r;
    // Count admissible hinges with the very test the residual applies.
    double n0[3], n1[3], e[3];
    out.admissible_edges += bending_internal::HingeNormals(a, b, c, d, terms.bending[h].min_norm0_sq,
                                                           terms.bending[h].min_norm1_sq, n0, n1, e);
  }
  double mismatch = 0.0;
  for (size_t i = 0; i < terms.mismatch_weight.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const double diff = y[3 * i + k] - terms.anchors(i, k);
      mismatch += terms.mismatch_weight[i] * diff * diff;
    }
  double reversibility = 0.0;
  for (const ReverseRow& row : terms.reverse)
    for (int k = 0; k < 3; ++k) {
      const double diff = row.bary[0] * y[3 * row.vertices[0] + k] +
                          row.bary[1] * y[3 * row.vertices[1] + k] +
                          row.bary[2] * y[3 * row.vertices[2] + k] - row.target[k];
      reversibility += row.weight * diff * diff;
    }
  out.membrane = p.alpha * membrane;
  out.bending = p.eta * bending;
  out.mismatch = mismatch;
  out.reversibility = reversibility;
  out.total = out.membrane + out.bending + out.mismatch + out.reversibility + out.fold + out.landmarks;
  return out;
}

std::vector<char> AdmissibleMask(const StepTerms& terms, const double* y) {
  if (!terms.has_bending()) return std::vector<char>(terms.hinges.size(), 1);  // nothing to mask
  std::vector<char> mask(terms.hinges.size());
  for (size_t h = 0; h < terms.hinges.size(); ++h) {
    const auto& v = terms.hinges[h];
    double n0[3], n1[3], e[3];
    mask[h] = bending_internal::HingeNormals(y + 3 * v[0], y + 3 * v[1], y + 3 * v[2], y + 3 * v[3],
                                             terms.bending[h].min_norm0_sq,
                                             terms.bending[h].min_norm1_sq, n0, n1, e);
  }
  return mask;
}

void AddResidualBlocks(const StepTerms& terms, double* y, const std::vector<char>* mask,
                       ceres::Problem* problem) {
  const ElasticParams& p = terms.elastic;
  if (p.alpha > 0.0)
    for (size_t t = 0; t < terms.triangles.size(); ++t) {
      const auto& v = terms.triangles[t];
      problem->AddResidualBlock(terms.harmonic ? DirichletResidual::Create(terms.membrane[t], p.alpha)
                                               : MembraneResidual::Create(terms.membrane[t], p, p.alpha),
                                nullptr, y + 3 * v[0], y + 3 * v[1], y + 3 * v[2]);
    }
  for (size_t t = 0; t < terms.fold_normals.size(); ++t) {
    const auto& v = terms.triangles[t];
    problem->AddResidualBlock(FoldPenaltyResidual::Create(terms.membrane[t].area, terms.fold_normals[t],
                                                          p.fold_margin, p.fold_weight),
                              nullptr, y + 3 * v[0], y + 3 * v[1], y + 3 * v[2]);
  }
  for (size_t k = 0; k < terms.landmark_vertices.size(); ++k)
    problem->AddResidualBlock(
        MismatchResidual::Create(terms.landmark_positions.row(k).transpose(), terms.landmark_weight), nullptr,
        y + 3 * terms.landmark_vertices[k]);
  if (terms.has_bending())
    for (size_t h = 0; h < terms.hinges.size(); ++h) {
      const auto& v = terms.hinges[h];
      problem->AddResidualBlock(
          CreateBendingResidual(p.bending, terms.bending[h], p.eta, mask ? &(*mask)[h] : nullptr),
          nullptr,
                                y + 3 * v[0], y + 3 * v[1], y + 3 * v[2], y + 3 * v[3]);
    }
  for (size_t i = 0; i < terms.mismatch_weight.size(); ++i)
    problem->AddResidualBlock(
        MismatchResidual::Create(terms.anchors.row(i).transpose(), terms.mismatch_weight[i]),
        nullptr, y + 3 * i);
  for (const ReverseRow& row : terms.reverse)
    problem->AddResidualBlock(ReversibilityResidual::Create(row.bary, row.target, row.weight),
                              nullptr, y + 3 * row.vertices[0], y + 3 * row.vertices[1],
                              y + 3 * row.vertices[2]);
}

void ParallelFor(int num_tasks, int threads, const std::function<void(int)>& task) {
  if (threads <= 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, num_tasks);
  if (threads <= 1) {
    for (int i = 0; i < num_tasks; ++i) task(i);
    return;
  }
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int i = next++; i < num_tasks; i = next++) task(i);
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& th : pool) th.join();
}

}  // namespace libmatch::internal
