// Internal (not installed). The reference path's objective (DESIGN §4b): a deformation step as a
// ceres::FirstOrderFunction over the 3·#V coordinates of Y (row-major), for
// ceres::GradientProblemSolver.
//
// Value and gradient are assembled per element of every term family (element_terms.h; Jets of
// 3·k coordinates for an element on k vertices, the membrane in its scalar form), in parallel
// over a fixed partition of each family's elements into chunks. Each element writes its gradient
// into its own slots; each vertex then sums its incident slots in a fixed order, and the chunk
// energies are added in chunk order. The result is therefore bit-identical for any thread count.
#pragma once

#include <ceres/first_order_function.h>

#include <memory>
#include <vector>

#include "libmatch/energy/deformation_step.h"

namespace libmatch::internal {

struct StepTerms;

class StepGradientFunction final : public ceres::FirstOrderFunction {
 public:
  // Keeps a copy of everything it needs from `step` (call step.Check() first); threads as in
  // util/parallel_for.h (0 = all cores). The admissible mask starts as "all hinges admissible
  // whose triangles are non-degenerate at the rest positions"; call RefreshAdmissible(y0).
  StepGradientFunction(const DeformationStep& step, int threads);
  // The same from a step's term table (shares its element table).
  StepGradientFunction(const StepTerms& terms, int threads);
  ~StepGradientFunction() override;

  // false (and no NaN handed on) when the energy or gradient is not finite, or a hinge marked
  // admissible has a degenerate triangle at y.
  bool Evaluate(const double* y, double* cost, double* gradient) const override;

  // The admissible-edge mask the bending terms use (paper §5.2): initially the one at the `y0`
  // given here; the solver refreshes it between iterations. Returns true if it changed.
  bool RefreshAdmissible(const double* y);
  const std::vector<char>& admissible() const { return admissible_; }
  int NumParameters() const override { return 3 * num_vertices_; }

 private:
  std::unique_ptr<StepTerms> terms_;
  int num_vertices_ = 0;
  int threads_ = 1;
  // Gradient slots: 3·k per element on k vertices, family after family (StepTerms::ForEach
  // order), and per vertex the list (CSR) of the slots that add up to its gradient.
  struct FamilyLayout {
    int slot_offset = 0, first_chunk = 0, num_chunks = 0;
  };
  std::vector<FamilyLayout> layout_;  // one per family
  int num_chunks_ = 0;
  std::vector<int> incidence_start_;
  std::vector<int> incidence_slot_;
  int vertex_chunks_ = 0;
  std::vector<char> admissible_;
  mutable std::vector<double> slots_;
  mutable std::vector<double> chunk_energy_;
  mutable std::vector<char> chunk_failed_;
};

}  // namespace libmatch::internal
