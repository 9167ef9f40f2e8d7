// Repeated deformation steps on one rest mesh: the stateful counterpart of SolveStep and
// EvaluateStep (deformation_step.h) for the alternating scheme, which solves a step of the same
// mesh in every outer iteration with new weights, anchors and reverse map.
//
// Built once per mesh, it keeps the element table (shell_elements.h); each step's weights, anchors
// and reverse rows become that step's residual blocks (Levenberg–Marquardt) or gradient function
// (L-BFGS). The admissible-edge mask is held fixed during each inner iteration and refreshed after
// it (paper §5.2): on the LM path at every Jacobian evaluation (the start of an iteration) by a
// ceres::EvaluationCallback, on the L-BFGS path by ending the Ceres solve when it changed and
// resuming with the new mask.
#pragma once

#include <memory>

#include "libmatch/energy/deformation_step.h"
#include "libmatch/energy/shell_elements.h"

namespace libmatch {
namespace internal {
struct StepTerms;
}  // namespace internal

class DeformationSolver {
 public:
  // `rest` must outlive the solver. Throws InputError as ShellElements does.
  explicit DeformationSolver(const TriangleMesh& rest);
  ~DeformationSolver();
  DeformationSolver(const DeformationSolver&) = delete;
  DeformationSolver& operator=(const DeformationSolver&) = delete;

  // As SolveStep(step, options, Y). step.rest must be this solver's mesh.
  StepReport Solve(const DeformationStep& step, const StepSolverOptions& options, Vertices* Y);
  // As EvaluateStep(step, Y). step.rest must be this solver's mesh.
  StepEnergies Evaluate(const DeformationStep& step, const Vertices& Y) const;

  const ShellElements& elements() const { return *elements_; }

 private:
  class LmProblem;
  struct Outcome {  // what a solver path reports back
    int iterations = 0, rounds = 1;
    bool failed = false, mask_changed = false;
    std::string message;
    double radius = 0;
  };
  // Both solve the step's term table (built once per Solve, also used for its energies).
  Outcome SolveLevenbergMarquardt(const internal::StepTerms& terms,
                                  const StepSolverOptions& options, Vertices* work);
  Outcome SolveLbfgs(const internal::StepTerms& terms, const StepSolverOptions& options,
                     Vertices* work);
  void CheckStep(const DeformationStep& step) const;

  const TriangleMesh& rest_;
  std::shared_ptr<const ShellElements> elements_;
};

}  // namespace libmatch
