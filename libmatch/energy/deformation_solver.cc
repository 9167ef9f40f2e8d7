#include "libmatch/energy/deformation_solver.h"

#include <ceres/evaluation_callback.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "libmatch/energy/internal/element_terms.h"
#include "libmatch/energy/internal/step_gradient_function.h"
#include "libmatch/energy/internal/step_terms.h"
#include "libmatch/util/error.h"
#include "libmatch/util/inline_openmp_regions.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch {
// The Levenberg–Marquardt problem of one step: every term of the step's term table (step_terms.h)
// as residual blocks on y_. The admissible mask is held fixed within one Ceres solve: an iteration
// callback ends the solve when an accepted step changes it, and SolveLevenbergMarquardt resumes
// with the new mask and the remaining budget. (Swapping the mask inside a solve changes the cost
// Ceres compares with its best point so far: when re-admitted hinges add more bending than the
// step saved, Ceres returned the start and discarded every step — SHREC'07 glasses: Y and Ỹ frozen
// for the first outer iterations, class mean 0.0347 -> 0.0380.) A problem built once per mesh,
// whose blocks read weights and anchors from storage overwritten in place, was measured slower with
// Ceres 2.1 (BENCHMARKS.md, "energy core"), so each step builds its blocks anew; the element table
// they read is the solver's, built once.
class DeformationSolver::LmProblem final : public ceres::EvaluationCallback,
                                           public ceres::IterationCallback {
 public:
  // `terms` must outlive the problem. Solves run at most max_iterations LM iterations.
  LmProblem(const internal::StepTerms& terms, const Vertices& Y, int max_iterations)
      : elements_(*terms.elements),
        bending_(terms.bending.weight > 0.0),
        max_iterations_(max_iterations),
        y_(Y),
        mask_(AdmissibleHinges(elements_, Y.data())) {
    ceres::Problem::Options options;
    options.disable_all_safety_checks = true;  // blocks are built here, consistently
    options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // held in storage_
    options.evaluation_callback = this;
    problem_ = std::make_unique<ceres::Problem>(options);
    internal::AddResidualBlocks(terms, y_.data(), &mask_, problem_.get(), &storage_);
  }

  // Ceres 2.1's trust-region loop also evaluates the Jacobian after accepting the step of its last
  // allowed iteration and then stops on the iteration limit without reading it (only the cost):
  // there the blocks evaluate residuals alone (ElementCost), which leaves every result as it was.
  void PrepareForEvaluation(bool evaluate_jacobians, bool) override {
    if (evaluate_jacobians) residuals_only_ = iterations_done_ >= max_iterations_;
  }
  // Called at the end of iteration 0, 1, … (ahead of Ceres' own termination tests). After an
  // accepted step y_ holds the new iterate (Ceres writes each evaluated point there, as the
  // problem has an evaluation callback): a changed mask ends the solve (see the class comment).
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    iterations_done_ = summary.iteration + 1;
    if (!bending_ || summary.iteration == 0 || !summary.step_is_successful)
      return ceres::SOLVER_CONTINUE;
    next_mask_ = AdmissibleHinges(elements_, y_.data());
    return next_mask_ == mask_ ? ceres::SOLVER_CONTINUE : ceres::SOLVER_TERMINATE_SUCCESSFULLY;
  }
  // The next solve: at most `max_iterations` iterations, with the mask at the current y_.
  void StartRound(int max_iterations) {
    max_iterations_ = max_iterations;
    iterations_done_ = 0;
    residuals_only_ = false;
    if (!bending_) return;
    next_mask_ = AdmissibleHinges(elements_, y_.data());
    if (next_mask_ == mask_) return;
    std::copy(next_mask_.begin(), next_mask_.end(), mask_.begin());  // the blocks point into mask_
    mask_changed_ = true;
  }

  ceres::Problem* problem() { return problem_.get(); }
  const Vertices& y() const { return y_; }
  bool mask_changed() const { return mask_changed_; }

 private:
  const ShellElements& elements_;
  const bool bending_;
  int max_iterations_;
  int iterations_done_ = 0;
  bool residuals_only_ = false;
  Vertices y_;  // the parameter blocks y_ + 3i
  std::vector<char> mask_, next_mask_;
  bool mask_changed_ = false;
  internal::BlockStorage storage_{&residuals_only_};  // the blocks' cost functions
  std::unique_ptr<ceres::Problem> problem_;  // last: destroyed first, its blocks read the above
};

DeformationSolver::DeformationSolver(const TriangleMesh& rest)
    : rest_(rest), elements_(std::make_shared<const ShellElements>(rest)) {}

DeformationSolver::~DeformationSolver() = default;

void DeformationSolver::CheckStep(const DeformationStep& step) const {
  step.Check();
  if (step.rest != &rest_)
    throw InputError("DeformationSolver: the step's rest mesh is not the solver's");
}

StepEnergies DeformationSolver::Evaluate(const DeformationStep& step, const Vertices& Y) const {
  CheckStep(step);
  internal::RequireShape(Y, rest_.num_vertices(), "Y");
  return internal::EvaluateTerms(internal::StepTerms(elements_, step), Y.data());
}

DeformationSolver::Outcome DeformationSolver::SolveLevenbergMarquardt(
    const internal::StepTerms& terms, const StepSolverOptions& options, Vertices* work) {
  Outcome out;
  out.rounds = 0;
  out.radius = options.initial_trust_region_radius;
  if (!(out.radius > 0.0) || !std::isfinite(out.radius))
    throw InputError("StepSolverOptions.initial_trust_region_radius must be finite and > 0");
  LmProblem lm(terms, *work, options.lm_max_iterations);
  if (lm.problem()->NumResidualBlocks() == 0 || options.lm_max_iterations == 0) {
    out.message = lm.problem()->NumResidualBlocks() == 0
                      ? "no residual blocks (alpha = eta = beta = gamma = 0)"
                      : "no iterations allowed";
    return out;
  }
  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  if (options.linear_solver == StepSolverOptions::LinearSolver::kConjugateGradients) {
    solver_options.linear_solver_type = ceres::CGNR;
    solver_options.preconditioner_type = ceres::JACOBI;
    solver_options.min_linear_solver_iterations = 0;
    solver_options.max_linear_solver_iterations = std::max(1, options.max_linear_iterations);
  } else {
    solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  }
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.function_tolerance = options.function_tolerance;
  // One Ceres thread: Ceres 2.1 adds the per-thread partial costs of a dynamically scheduled
  // evaluation, so with more threads the cost's last bits (and through the step-acceptance test
  // the whole result) depend on the schedule. The match pipeline's results were measured to differ
  // between threads = 1 and 2 with it, and to be bit-identical with one thread (BENCHMARKS.md,
  // "energy core").
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  solver_options.callbacks.push_back(&lm);  // counts the iterations, watches the mask
  // Rounds of one fixed mask each, sharing the iteration budget (as the L-BFGS path below).
  int budget = options.lm_max_iterations;
  while (budget > 0) {
    lm.StartRound(budget);
    solver_options.max_num_iterations = budget;
    solver_options.initial_trust_region_radius = std::clamp(out.radius, 1e-6, 1e12);
    ceres::Solver::Summary summary;
    {
      const InlineOpenMpRegions inline_regions;  // CHOLMOD's regions (inline_openmp_regions.h)
      ceres::Solve(solver_options, lm.problem(), &summary);
    }
    const int done = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
    out.iterations += done;
    budget -= std::max(done, 1);
    ++out.rounds;
    out.message = summary.BriefReport();
    if (!summary.iterations.empty()) out.radius = summary.iterations.back().trust_region_radius;
    out.failed = summary.termination_type == ceres::USER_FAILURE ||
                 (summary.termination_type == ceres::FAILURE && !summary.IsSolutionUsable());
    if (summary.termination_type != ceres::USER_SUCCESS) break;  // not a mask change
  }
  out.mask_changed = lm.mask_changed();
  *work = lm.y();
  return out;
}

DeformationSolver::Outcome DeformationSolver::SolveLbfgs(const internal::StepTerms& terms,
                                                         const StepSolverOptions& options,
                                                         Vertices* work) {
  // GradientProblemSolver has no evaluation callback: an iteration callback ends the solve when
  // the mask at the new iterate differs, and the solve resumes with it and the remaining budget.
  class MaskWatcher : public ceres::IterationCallback {
   public:
    MaskWatcher(const ShellElements& elements, const double* y, const std::vector<char>& mask)
        : elements_(elements), y_(y), mask_(mask) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
      if (summary.iteration == 0 || !summary.step_is_successful) return ceres::SOLVER_CONTINUE;
      return AdmissibleHinges(elements_, y_) == mask_ ? ceres::SOLVER_CONTINUE
                                                      : ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }

   private:
    const ShellElements& elements_;
    const double* y_;
    const std::vector<char>& mask_;
  };

  Outcome out;
  out.rounds = 0;
  auto* function = new internal::StepGradientFunction(internal::StepTerms(terms),
                                                      ResolveThreads(options.threads));
  function->RefreshAdmissible(work->data());
  ceres::GradientProblem problem(function);
  for (int budget = options.max_iterations; budget > 0;) {
    MaskWatcher watcher(*elements_, work->data(), function->admissible());
    ceres::GradientProblemSolver::Options solver_options;
    solver_options.line_search_direction_type = ceres::LBFGS;
    solver_options.line_search_type = ceres::WOLFE;
    solver_options.max_lbfgs_rank = options.lbfgs_rank;
    solver_options.max_num_iterations = budget;
    solver_options.gradient_tolerance = options.gradient_tolerance;
    solver_options.function_tolerance = options.function_tolerance;
    solver_options.logging_type = ceres::SILENT;
    solver_options.update_state_every_iteration = true;
    solver_options.callbacks.push_back(&watcher);
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(solver_options, problem, work->data(), &summary);
    const int done = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
    out.iterations += done;
    budget -= std::max(done, 1);
    ++out.rounds;
    out.message = summary.BriefReport();
    // A line-search FAILURE (e.g. no further decrease at round-off) keeps the best iterate; the
    // energy test in Solve decides whether it is usable.
    if (summary.termination_type == ceres::USER_FAILURE) out.failed = true;
    if (summary.termination_type != ceres::USER_SUCCESS) break;  // not a mask change
    out.mask_changed |= function->RefreshAdmissible(work->data());
  }
  return out;
}

StepReport DeformationSolver::Solve(const DeformationStep& step, const StepSolverOptions& options,
                                    Vertices* Y) {
  const auto start = std::chrono::steady_clock::now();
  CheckStep(step);
  if (Y == nullptr) throw InputError("SolveStep: Y is null");
  internal::RequireShape(*Y, rest_.num_vertices(), "Y");
  if (options.max_iterations < 0 || options.lm_max_iterations < 0)
    throw InputError("StepSolverOptions: iteration caps must be >= 0");

  const internal::StepTerms terms(elements_, step);
  StepReport report;
  report.initial = internal::EvaluateTerms(terms, Y->data());
  Vertices work = *Y;
  const bool lm = options.path == SolverPath::kLevenbergMarquardt;
  const Outcome out =
      lm ? SolveLevenbergMarquardt(terms, options, &work) : SolveLbfgs(terms, options, &work);
  if (lm) report.trust_region_radius = out.radius;
  report.iterations = out.iterations;
  report.message = out.message;
  if (out.rounds > 1)
    report.message += " (" + std::to_string(out.rounds) + " rounds: admissible set refreshed)";
  else if (out.mask_changed)
    report.message += " (admissible set refreshed)";

  bool finite = work.allFinite();
  if (finite) {
    report.final = internal::EvaluateTerms(terms, work.data());
    finite = std::isfinite(report.final.total);
  }
  // Each inner iteration decreases its own (fixed-mask) energy; hinges that become admissible add
  // their terms, so the total may end above the initial value only when the mask changed.
  const double slack = 1e-12 * std::abs(report.initial.total);
  const bool decreased = report.final.total <= report.initial.total + slack || out.mask_changed ||
                         report.final.admissible_edges != report.initial.admissible_edges;
  report.success = finite && !out.failed && decreased;
  if (report.success) {
    *Y = work;
  } else {
    if (!finite)
      report.message = "solver produced a non-finite result; Y left unchanged. " + report.message;
    else if (!out.failed)
      report.message = "energy increased; Y left unchanged. " + report.message;
    else
      report.message = "solver failed; Y left unchanged. " + report.message;
    report.final = report.initial;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

StepReport SolveStep(const DeformationStep& step, const StepSolverOptions& options, Vertices* Y) {
  if (step.rest == nullptr) throw InputError("DeformationStep.rest is null");
  return DeformationSolver(*step.rest).Solve(step, options, Y);
}

}  // namespace libmatch
