#include "libmatch/energy/internal/step_gradient_function.h"

#include <algorithm>
#include <cmath>

#include "libmatch/energy/internal/step_terms.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch::internal {
namespace {

constexpr int kElementChunk = 256;  // elements per task: fixed, so sums do not depend on threads
constexpr int kVertexChunk = 512;

int NumChunks(int n, int chunk) { return (n + chunk - 1) / chunk; }

}  // namespace

StepGradientFunction::StepGradientFunction(const DeformationStep& step, int threads)
    : StepGradientFunction(StepTerms(step), threads) {}

StepGradientFunction::StepGradientFunction(const StepTerms& terms, int threads)
    : terms_(std::make_unique<StepTerms>(terms)),
      num_vertices_(terms.num_vertices),
      threads_(threads) {
  // Slots and chunks, family after family; incidences in that order — the fixed summation order.
  int slots = 0;
  std::vector<int> count(num_vertices_ + 1, 0);
  terms_->ForEach([&](const auto& family) {
    FamilyLayout layout;
    layout.slot_offset = slots;
    layout.first_chunk = num_chunks_;
    layout.num_chunks = NumChunks(family.size(), kElementChunk);
    layout_.push_back(layout);
    num_chunks_ += layout.num_chunks;
    slots += 3 * family.kVertices * family.size();
    for (int e = 0; e < family.size(); ++e)
      for (int v : family.vertices(e)) ++count[v + 1];
  });
  slots_.assign(slots, 0.0);
  incidence_start_.assign(num_vertices_ + 1, 0);
  for (int i = 0; i < num_vertices_; ++i)
    incidence_start_[i + 1] = incidence_start_[i] + count[i + 1];
  incidence_slot_.resize(incidence_start_.back());
  std::vector<int> fill(incidence_start_.begin(), incidence_start_.end() - 1);
  size_t f = 0;
  terms_->ForEach([&](const auto& family) {
    int slot = layout_[f++].slot_offset;
    for (int e = 0; e < family.size(); ++e)
      for (int v : family.vertices(e)) {
        incidence_slot_[fill[v]++] = slot;
        slot += 3;
      }
  });
  // Every rest hinge is admissible at the rest positions (BendingRest rejects degenerate ones).
  admissible_.assign(terms_->elements->hinges.size(), 1);
  vertex_chunks_ = NumChunks(num_vertices_, kVertexChunk);
  chunk_energy_.assign(num_chunks_, 0.0);
  chunk_failed_.assign(num_chunks_, 0);
}

StepGradientFunction::~StepGradientFunction() = default;

bool StepGradientFunction::RefreshAdmissible(const double* y) {
  std::vector<char> mask = AdmissibleHinges(*terms_->elements, y);
  const bool changed = mask != admissible_;
  admissible_.swap(mask);
  return changed;
}

bool StepGradientFunction::Evaluate(const double* y, double* cost, double* gradient) const {
  const bool want_gradient = gradient != nullptr;
  std::fill(chunk_failed_.begin(), chunk_failed_.end(), 0);
  // Task c evaluates chunk c of the family it falls in: energies into chunk_energy_[c], element
  // gradients into their slots.
  ParallelFor(num_chunks_, threads_, [&](int task) {
    size_t f = 0;
    terms_->ForEach([&](const auto& unmasked) {
      const FamilyLayout& layout = layout_[f++];
      const int c = task - layout.first_chunk;
      if (c < 0 || c >= layout.num_chunks) return;
      const auto& family = WithMask(unmasked, &admissible_);
      constexpr int n = 3 * std::decay_t<decltype(unmasked)>::kVertices;
      const int end = std::min(family.size(), (c + 1) * kElementChunk);
      double sum = 0.0;
      for (int e = c * kElementChunk; e < end; ++e) {
        double value = 0.0;
        double* g = want_gradient ? &slots_[layout.slot_offset + n * e] : nullptr;
        if (!ElementEnergy(family, e, y, &value, g)) chunk_failed_[task] = 1;
        sum += value;
      }
      chunk_energy_[task] = sum;
    });
  });
  for (char failed : chunk_failed_)
    if (failed) return false;
  double total = 0.0;
  for (double e : chunk_energy_) total += e;
  if (!std::isfinite(total)) return false;
  if (want_gradient) {
    // Each vertex sums its incident slots in their fixed order.
    ParallelFor(vertex_chunks_, threads_, [&](int c) {
      const int end = std::min(num_vertices_, (c + 1) * kVertexChunk);
      for (int i = c * kVertexChunk; i < end; ++i) {
        double g[3] = {0.0, 0.0, 0.0};
        for (int j = incidence_start_[i]; j < incidence_start_[i + 1]; ++j) {
          const double* s = &slots_[incidence_slot_[j]];
          for (int d = 0; d < 3; ++d) g[d] += s[d];
        }
        for (int d = 0; d < 3; ++d) gradient[3 * i + d] = g[d];
      }
    });
    for (int i = 0; i < 3 * num_vertices_; ++i)
      if (!std::isfinite(gradient[i])) return false;
  }
  *cost = total;
  return true;
}

}  // namespace libmatch::internal
