#include "libmatch/energy/deformation_step.h"

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "libmatch/energy/step_gradient_function.h"
#include "libmatch/energy/step_terms.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch {
namespace {

void RequireFinite(const Eigen::Ref<const Eigen::MatrixXd>& A, const std::string& name) {
  for (int i = 0; i < A.rows(); ++i)
    for (int j = 0; j < A.cols(); ++j)
      if (!std::isfinite(A(i, j)))
        throw InputError(name + " has a non-finite entry in row " + std::to_string(i));
}

void RequireShape(const Vertices& Y, int rows, const std::string& name) {
  if (Y.rows() != rows)
    throw InputError(name + " has " + std::to_string(Y.rows()) + " rows, expected " +
                     std::to_string(rows));
  RequireFinite(Y, name);
}

}  // namespace

void DeformationStep::Check() const {
  if (rest == nullptr) throw InputError("DeformationStep.rest is null");
  elastic.Check();
  const int n = rest->num_vertices();
  if (!std::isfinite(beta) || beta < 0.0)
    throw InputError("DeformationStep.beta must be finite and >= 0, got " + std::to_string(beta));
  if (!std::isfinite(gamma) || gamma < 0.0)
    throw InputError("DeformationStep.gamma must be finite and >= 0, got " + std::to_string(gamma));
  if (beta > 0.0) RequireShape(anchors, n, "DeformationStep.anchors");
  if (gamma > 0.0) {
    if (reverse_map == nullptr) throw InputError("DeformationStep.reverse_map is null but gamma > 0");
    const int m = reverse_map->size();
    RequireShape(reverse_targets, m, "DeformationStep.reverse_targets");
    if (reverse_mass.size() != m)
      throw InputError("DeformationStep.reverse_mass has " + std::to_string(reverse_mass.size()) +
                       " entries, expected " + std::to_string(m) + " (one per reverse_map row)");
    for (int j = 0; j < m; ++j)
      if (!std::isfinite(reverse_mass(j)) || reverse_mass(j) < 0.0)
        throw InputError("DeformationStep.reverse_mass(" + std::to_string(j) +
                         ") must be finite and >= 0");
    try {
      reverse_map->Check(rest->num_faces(), 1e-6);
    } catch (const InputError& e) {
      throw InputError(std::string("DeformationStep.reverse_map: ") + e.what());
    }
  }
  if (elastic.fold_weight > 0.0) {
    if (fold_normals.rows() != rest->num_faces())
      throw InputError("DeformationStep.fold_normals has " + std::to_string(fold_normals.rows()) +
                       " rows, expected " + std::to_string(rest->num_faces()) + " (one per face)");
    RequireFinite(fold_normals, "DeformationStep.fold_normals");
  }
  if (!std::isfinite(landmark_weight) || landmark_weight < 0.0)
    throw InputError("DeformationStep.landmark_weight must be finite and >= 0");
  if (landmark_weight > 0.0) {
    RequireShape(landmark_positions, static_cast<int>(landmark_vertices.size()), "DeformationStep.landmark_positions");
    for (int v : landmark_vertices)
      if (v < 0 || v >= n)
        throw InputError("DeformationStep.landmark_vertices: vertex " + std::to_string(v) + " is outside [0, " +
                         std::to_string(n) + ")");
  }
}

StepEnergies EvaluateStep(const DeformationStep& step, const Vertices& Y) {
  step.Check();
  RequireShape(Y, step.rest->num_vertices(), "Y");
  const internal::StepTerms terms(step);
  return internal::EvaluateTerms(terms, Y.data());
}

StepReport SolveStep(const DeformationStep& step, const StepSolverOptions& options, Vertices* Y) {
  const auto start = std::chrono::steady_clock::now();
  step.Check();
  if (Y == nullptr) throw InputError("SolveStep: Y is null");
  RequireShape(*Y, step.rest->num_vertices(), "Y");
  if (options.max_iterations < 0 || options.lm_max_iterations < 0)
    throw InputError("StepSolverOptions: iteration caps must be >= 0");

  StepReport report;
  const internal::StepTerms terms(step);
  report.initial = internal::EvaluateTerms(terms, Y->data());
  Vertices work = *Y;
  const int threads = ResolveThreads(options.threads);
  bool failed = false;
  std::string last_message;
  int rounds = 0;
  double last_radius = options.initial_trust_region_radius;

  // The admissible-edge mask is held fixed during each inner iteration (so the energy the solver
  // sees is continuous) and refreshed after each one (paper §5.2): an iteration callback computes
  // the mask at the new iterate and, if it differs, ends the Ceres solve; the solve then resumes
  // from there with the new mask and the remaining iteration budget.
  std::vector<char> mask = AdmissibleHinges(*terms.elements, work.data());
  std::vector<char> next_mask;
  class MaskWatcher : public ceres::IterationCallback {
   public:
    MaskWatcher(const internal::StepTerms& terms, const double* y, const std::vector<char>& mask,
                std::vector<char>* next)
        : terms_(terms), y_(y), mask_(mask), next_(next) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
      if (summary.iteration == 0 || !summary.step_is_successful) return ceres::SOLVER_CONTINUE;
      *next_ = AdmissibleHinges(*terms_.elements, y_);
      return *next_ == mask_ ? ceres::SOLVER_CONTINUE : ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }

   private:
    const internal::StepTerms& terms_;
    const double* y_;
    const std::vector<char>& mask_;
    std::vector<char>* next_;
  };

  if (options.path == SolverPath::kLbfgs) {
    auto* function = new StepGradientFunction(terms, threads);
    function->RefreshAdmissible(work.data());
    ceres::GradientProblem problem(function);
    int budget = options.max_iterations;
    while (budget > 0) {
      mask = function->admissible();
      MaskWatcher watcher(terms, work.data(), mask, &next_mask);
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
      ceres::Solve(solver_options, problem, work.data(), &summary);
      const int done = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
      report.iterations += done;
      budget -= std::max(done, 1);
      ++rounds;
      last_message = summary.BriefReport();
      // A line-search FAILURE (e.g. no further decrease at round-off) keeps the best iterate;
      // the energy test below decides whether it is usable.
      if (summary.termination_type == ceres::USER_FAILURE) failed = true;
      if (summary.termination_type != ceres::USER_SUCCESS) break;  // not a mask change
      function->RefreshAdmissible(work.data());
    }
  } else {
    ceres::Problem::Options problem_options;
    problem_options.enable_fast_removal = false;
    problem_options.disable_all_safety_checks = true;  // blocks are built here, consistently
    ceres::Problem problem(problem_options);
    internal::AddResidualBlocks(terms, work.data(), &mask, &problem);
    if (problem.NumResidualBlocks() == 0) {
      last_message = "no residual blocks (alpha = eta = beta = gamma = 0)";
    }
    int budget = problem.NumResidualBlocks() > 0 ? options.lm_max_iterations : 0;
    double radius = options.initial_trust_region_radius;
    if (!(radius > 0.0) || !std::isfinite(radius))
      throw InputError("StepSolverOptions.initial_trust_region_radius must be finite and > 0");
    while (budget > 0) {
      MaskWatcher watcher(terms, work.data(), mask, &next_mask);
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
      solver_options.max_num_iterations = budget;
      solver_options.initial_trust_region_radius = std::clamp(radius, 1e-6, 1e12);
      solver_options.gradient_tolerance = options.gradient_tolerance;
      solver_options.function_tolerance = options.function_tolerance;
      solver_options.num_threads = threads;
      solver_options.logging_type = ceres::SILENT;
      solver_options.update_state_every_iteration = true;
      solver_options.callbacks.push_back(&watcher);
      ceres::Solver::Summary summary;
      ceres::Solve(solver_options, &problem, &summary);
      const int done = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
      report.iterations += done;
      budget -= std::max(done, 1);
      ++rounds;
      last_message = summary.BriefReport();
      if (!summary.iterations.empty()) radius = last_radius = summary.iterations.back().trust_region_radius;
      if (summary.termination_type == ceres::USER_FAILURE ||
          (summary.termination_type == ceres::FAILURE && !summary.IsSolutionUsable()))
        failed = true;
      if (summary.termination_type != ceres::USER_SUCCESS) break;
      // The residual blocks hold pointers into `mask`: overwrite its contents, never its buffer.
      std::copy(next_mask.begin(), next_mask.end(), mask.begin());
    }
  }
  if (options.path == SolverPath::kLevenbergMarquardt) report.trust_region_radius = last_radius;
  report.message = last_message + (rounds > 1 ? " (" + std::to_string(rounds) +
                                                     " rounds: admissible set refreshed)"
                                              : std::string());
  const bool user_failure = failed;

  bool finite = work.allFinite();
  if (finite) {
    report.final = internal::EvaluateTerms(terms, work.data());
    finite = std::isfinite(report.final.total);
  }
  // Each round decreases its own (fixed-mask) energy; across rounds hinges that become admissible
  // add their terms, so the total may end above the initial value only when the mask changed.
  const double slack = 1e-12 * std::abs(report.initial.total);
  const bool decreased = report.final.total <= report.initial.total + slack || rounds > 1 ||
                         report.final.admissible_edges != report.initial.admissible_edges;
  report.success = finite && !user_failure && decreased;
  if (report.success) {
    *Y = work;
  } else {
    if (!finite) report.message = "solver produced a non-finite result; Y left unchanged. " + report.message;
    else if (!user_failure) report.message = "energy increased; Y left unchanged. " + report.message;
    else report.message = "solver failed; Y left unchanged. " + report.message;
    report.final = report.initial;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace libmatch
