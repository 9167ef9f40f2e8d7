#include "libmatch/energy/deformation_step.h"

#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>

#include "libmatch/energy/step_gradient_function.h"
#include "libmatch/energy/step_terms.h"
#include "libmatch/util/error.h"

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

int ResolveThreads(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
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
  bool user_failure = false;

  if (options.path == SolverPath::kLbfgs) {
    ceres::GradientProblem problem(new StepGradientFunction(step, threads));
    ceres::GradientProblemSolver::Options solver_options;
    solver_options.line_search_direction_type = ceres::LBFGS;
    solver_options.line_search_type = ceres::WOLFE;
    solver_options.max_lbfgs_rank = options.lbfgs_rank;
    solver_options.max_num_iterations = options.max_iterations;
    solver_options.gradient_tolerance = options.gradient_tolerance;
    solver_options.function_tolerance = options.function_tolerance;
    solver_options.logging_type = ceres::SILENT;
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(solver_options, problem, work.data(), &summary);
    report.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
    report.message = summary.BriefReport();
    user_failure = summary.termination_type == ceres::USER_FAILURE;
  } else {
    ceres::Problem::Options problem_options;
    problem_options.enable_fast_removal = false;
    ceres::Problem problem(problem_options);
    internal::AddResidualBlocks(terms, work.data(), &problem);
    ceres::Solver::Options solver_options;
    solver_options.minimizer_type = ceres::TRUST_REGION;
    solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver_options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    solver_options.max_num_iterations = options.lm_max_iterations;
    solver_options.gradient_tolerance = options.gradient_tolerance;
    solver_options.function_tolerance = options.function_tolerance;
    solver_options.num_threads = threads;
    solver_options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    if (problem.NumResidualBlocks() > 0) {
      ceres::Solve(solver_options, &problem, &summary);
      report.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
      report.message = summary.BriefReport();
      user_failure = summary.termination_type == ceres::USER_FAILURE ||
                     (summary.termination_type == ceres::FAILURE && summary.iterations.empty());
    } else {
      report.message = "no residual blocks (alpha = eta = beta = gamma = 0)";
    }
  }

  bool finite = work.allFinite();
  if (finite) {
    report.final = internal::EvaluateTerms(terms, work.data());
    finite = std::isfinite(report.final.total);
  }
  const double slack = 1e-12 * std::abs(report.initial.total);
  report.success = finite && !user_failure && report.final.total <= report.initial.total + slack;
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
