// The reference path's objective (DESIGN §4b): a deformation step as a ceres::FirstOrderFunction
// over the 3·#V coordinates of Y (row-major), for ceres::GradientProblemSolver.
//
// Value and gradient are assembled per element with Jets (Jet<double,9> per triangle, scalar
// membrane form; Jet<double,12> per hinge), in parallel over a fixed partition of the elements
// into chunks. Each element writes its gradient into its own slots; each vertex then sums its
// incident slots in a fixed order, and the chunk energies are added in chunk order. The result is
// therefore bit-identical for any thread count.
#pragma once

#include <memory>
#include <vector>

#include <ceres/first_order_function.h>

#include "libmatch/energy/deformation_step.h"

namespace libmatch {

namespace internal {
struct StepTerms;
}

class StepGradientFunction final : public ceres::FirstOrderFunction {
 public:
  // Keeps a copy of everything it needs from `step` (call step.Check() first); threads ≤ 0 means
  // std::thread::hardware_concurrency(). The admissible mask starts as "all hinges admissible
  // whose triangles are non-degenerate at the rest positions"; call RefreshAdmissible(y0).
  StepGradientFunction(const DeformationStep& step, int threads);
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
  std::unique_ptr<internal::StepTerms> terms_;
  int num_vertices_ = 0;
  int threads_ = 1;
  // Gradient slots: [9 per triangle | 12 per hinge | 3 per reverse row], and per vertex the list
  // (CSR) of (slot offset, coefficient) pairs that add up to its gradient.
  int hinge_offset_ = 0, reverse_offset_ = 0;
  std::vector<int> incidence_start_;
  std::vector<int> incidence_offset_;
  std::vector<double> incidence_coefficient_;
  std::vector<char> admissible_;
  mutable std::vector<double> slots_;
  mutable std::vector<double> chunk_energy_;
};

}  // namespace libmatch
