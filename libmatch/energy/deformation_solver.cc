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

#include "libmatch/energy/element_terms.h"
#include "libmatch/energy/step_gradient_function.h"
#include "libmatch/energy/step_terms.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parallel_for.h"

namespace libmatch {
namespace {

// ---- The reusable problem's residuals: the formulas of bending.h, mismatch.h and
// reversibility.h, with weights, anchors and rows read from the solver's storage. ----

struct SharedBendingResidual {
  BendingModel model;
  const BendingRest* rest;
  double unit_scale;          // √(2 l̂²/d̂)
  const double* root_weight;  // √η
  const char* admissible;
  template <typename T>
  bool operator()(const T* y0, const T* y1, const T* o0, const T* o1, T* r) const {
    const double scale = unit_scale * *root_weight;
    if (model == BendingModel::kDiscreteShells)
      return bending_internal::DiscreteShellsResidual(*rest, scale, admissible, y0, y1, o0, o1, r);
    return bending_internal::CosineResidual(*rest, scale, admissible, y0, y1, o0, o1, r);
  }
};

struct SharedMismatchResidual {
  const double* anchor;  // a_i
  const double* scale;   // √(2 β m_i)
  template <typename T>
  bool operator()(const T* y, T* r) const {
    MismatchResidual::Residual(anchor, *scale, y, r);
    return true;
  }
};

struct SharedRow {
  std::array<int, 3> vertices;
  double bary[3], target[3];
  double scale;  // √(2 γ m̃_j)
};

struct SharedReversibilityResidual {
  const SharedRow* row;
  template <typename T>
  bool operator()(const T* ya, const T* yb, const T* yc, T* r) const {
    ReversibilityResidual::Residual(row->bary, row->target, row->scale, ya, yb, yc, r);
    return true;
  }
};

// The families of those residuals (element_terms.h), for AddElementBlock.
struct SharedBendingTerm {
  static constexpr int kVertices = 4, kResiduals = 1;
  const ShellElements* elements;
  BendingModel model;
  const std::vector<double>* unit_scale;
  const double* root_weight;
  const std::vector<char>* mask;
  int size() const { return static_cast<int>(elements->hinges.size()); }
  std::array<int, 4> vertices(int e) const { return elements->hinges[e]; }
  SharedBendingResidual residual(int e) const {
    return {model, &elements->bending[e], (*unit_scale)[e], root_weight, &(*mask)[e]};
  }
};

struct SharedMismatchTerm {
  static constexpr int kVertices = 1, kResiduals = 3;
  const Vertices* anchors;
  const std::vector<double>* scale;
  int size() const { return static_cast<int>(scale->size()); }
  std::array<int, 1> vertices(int e) const { return {e}; }
  SharedMismatchResidual residual(int e) const { return {anchors->data() + 3 * e, &(*scale)[e]}; }
};

struct SharedReversibilityTerm {
  static constexpr int kVertices = 3, kResiduals = 3;
  const std::vector<SharedRow>* rows;
  int size() const { return static_cast<int>(rows->size()); }
  std::array<int, 3> vertices(int e) const { return (*rows)[e].vertices; }
  SharedReversibilityResidual residual(int e) const { return {&(*rows)[e]}; }
};

// Terms only the one-step form of LmProblem carries.
bool NeedsTermTable(const DeformationStep& step) {
  return step.elastic.model != DeformationModel::kElastic || step.elastic.fold_weight > 0.0 ||
         (step.landmark_weight > 0.0 && !step.landmark_vertices.empty());
}

bool SameMaterial(const ElasticParams& a, const ElasticParams& b) {
  return a.alpha == b.alpha && a.mu == b.mu && a.lambda == b.lambda && a.epsilon == b.epsilon &&
         a.bending == b.bending;
}

}  // namespace

// One ceres::Problem for every LM step of a mesh: the membrane blocks are fixed, the others read
// the storage below, which Update overwrites (reverse blocks are replaced when the reverse map
// moved to other faces). It is also the problem's evaluation callback that
// refreshes the admissible mask at the start of every inner iteration.
class DeformationSolver::LmProblem final : public ceres::EvaluationCallback {
 public:
  LmProblem(const ShellElements& elements, const DeformationStep& step)
      : elements_(elements),
        elastic_(step.elastic),
        bending_(step.elastic.eta > 0.0),
        mismatch_(step.beta > 0.0),
        num_rows_(step.gamma > 0.0 ? step.reverse_map->size() : 0),
        y_(elements.num_vertices, 3),
        mask_(elements.hinges.size(), 1) {
    ceres::Problem::Options options;
    options.enable_fast_removal =
        num_rows_ > 0;                         // reverse rows are replaced when their face changes
    options.disable_all_safety_checks = true;  // blocks are built here, consistently
    options.evaluation_callback = this;
    problem_ = std::make_unique<ceres::Problem>(options);
    double* y = y_.data();
    y_.setZero();
    if (elastic_.alpha > 0.0)
      internal::AddFamilyBlocks(internal::MembraneTerm(&elements, elastic_), y, problem_.get());
    if (bending_) {
      for (const BendingRest& rest : elements.bending)
        bending_unit_scale_.push_back(std::sqrt(2.0 * rest.length_sq_over_d));
      internal::AddFamilyBlocks(SharedBendingTerm{&elements, elastic_.bending, &bending_unit_scale_,
                                                  &bending_root_weight_, &mask_},
                                y, problem_.get());
    }
    if (mismatch_) {
      anchors_ = Vertices::Zero(elements.num_vertices, 3);
      mismatch_scale_.assign(elements.num_vertices, 0.0);
      internal::AddFamilyBlocks(SharedMismatchTerm{&anchors_, &mismatch_scale_}, y, problem_.get());
    }
    rows_.assign(num_rows_, SharedRow{{-1, -1, -1}, {0, 0, 0}, {0, 0, 0}, 0.0});
    row_blocks_.assign(num_rows_, nullptr);  // added by the first Update
  }

  // Every term of `step` as blocks of its own term table (step_terms.h), for the terms the shared
  // storage above does not hold (the harmonic model, the fold penalty, landmark anchors). Such a
  // problem serves one step only (Fits is false).
  LmProblem(std::shared_ptr<const ShellElements> shared, const DeformationStep& step)
      : elements_(*shared),
        elastic_(step.elastic),
        bending_(step.elastic.eta > 0.0),
        mismatch_(false),
        num_rows_(0),
        y_(shared->num_vertices, 3),
        mask_(shared->hinges.size(), 1),
        term_table_(std::make_unique<internal::StepTerms>(shared, step)) {
    ceres::Problem::Options options;
    options.disable_all_safety_checks = true;
    options.evaluation_callback = this;
    problem_ = std::make_unique<ceres::Problem>(options);
    y_.setZero();
    internal::AddResidualBlocks(*term_table_, y_.data(), &mask_, problem_.get());
  }

  // Whether this problem has the blocks `step` needs (otherwise build a new one).
  bool Fits(const DeformationStep& step) const {
    if (term_table_ != nullptr) return false;
    return SameMaterial(elastic_, step.elastic) && bending_ == (step.elastic.eta > 0.0) &&
           mismatch_ == (step.beta > 0.0) &&
           num_rows_ == (step.gamma > 0.0 ? step.reverse_map->size() : 0);
  }

  // Overwrites the weights, anchors, reverse rows, the parameters (from Y) and the mask.
  void Update(const DeformationStep& step, const Vertices& Y) {
    std::copy(Y.data(), Y.data() + Y.size(), y_.data());
    if (term_table_ != nullptr) {  // built for this very step: only Y and the mask are new
      const std::vector<char> mask = AdmissibleHinges(elements_, y_.data());
      std::copy(mask.begin(), mask.end(), mask_.begin());  // the blocks point into mask_
      mask_changed_ = false;
      return;
    }
    bending_root_weight_ = std::sqrt(step.elastic.eta);
    if (mismatch_) {
      std::copy(step.anchors.data(), step.anchors.data() + step.anchors.size(), anchors_.data());
      const Eigen::VectorXd& mass = step.rest->vertex_mass();
      for (int i = 0; i < elements_.num_vertices; ++i)
        mismatch_scale_[i] = std::sqrt(2.0 * step.beta * mass(i));
    }
    // Reverse rows: values in place; if any row moved to another face, its block must change,
    // and all reverse blocks are replaced (removed last-first, re-added in row order) so that the
    // problem's block order is always that of a freshly built one — a run resumed from a
    // checkpoint then repeats the uninterrupted run bit for bit.
    const Faces& F = step.rest->F();
    bool moved = false;
    for (int j = 0; j < num_rows_; ++j) {
      const SurfacePoint& q = (*step.reverse_map)[j];
      SharedRow& row = rows_[j];
      const std::array<int, 3> vertices = {F(q.face, 0), F(q.face, 1), F(q.face, 2)};
      moved |= vertices != row.vertices;
      row.vertices = vertices;
      for (int k = 0; k < 3; ++k) {
        row.bary[k] = q.bary[k];
        row.target[k] = step.reverse_targets(j, k);
      }
      row.scale = std::sqrt(2.0 * step.gamma * step.reverse_mass(j));
    }
    if (moved) {
      for (int j = num_rows_ - 1; j >= 0; --j)
        if (row_blocks_[j] != nullptr) problem_->RemoveResidualBlock(row_blocks_[j]);
      const SharedReversibilityTerm term{&rows_};
      for (int j = 0; j < num_rows_; ++j)
        row_blocks_[j] = internal::AddElementBlock(term, j, y_.data(), problem_.get());
    }
    const std::vector<char> mask = AdmissibleHinges(elements_, y_.data());
    std::copy(mask.begin(), mask.end(), mask_.begin());  // the blocks point into mask_
    mask_changed_ = false;
  }

  // Ceres calls this with evaluate_jacobians at the start of every inner iteration (at the new
  // iterate, already in y_): the mask is refreshed there and held until the next one.
  void PrepareForEvaluation(bool evaluate_jacobians, bool) override {
    if (!evaluate_jacobians || !bending_) return;
    next_mask_ = AdmissibleHinges(elements_, y_.data());
    if (next_mask_ == mask_) return;
    std::copy(next_mask_.begin(), next_mask_.end(), mask_.begin());  // the blocks point into mask_
    mask_changed_ = true;
  }

  ceres::Problem* problem() { return problem_.get(); }
  Vertices& y() { return y_; }
  bool mask_changed() const { return mask_changed_; }

 private:
  const ShellElements& elements_;
  const ElasticParams elastic_;
  const bool bending_, mismatch_;
  const int num_rows_;
  Vertices y_;  // the parameter blocks y_ + 3i
  std::vector<char> mask_, next_mask_;
  bool mask_changed_ = false;
  std::vector<double> bending_unit_scale_;
  double bending_root_weight_ = 0.0;
  Vertices anchors_;
  std::vector<double> mismatch_scale_;
  std::vector<SharedRow> rows_;
  std::vector<ceres::ResidualBlockId> row_blocks_;
  std::unique_ptr<internal::StepTerms> term_table_;  // the one-step form only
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
    const DeformationStep& step, const StepSolverOptions& options, Vertices* work) {
  Outcome out;
  out.radius = options.initial_trust_region_radius;
  if (!(out.radius > 0.0) || !std::isfinite(out.radius))
    throw InputError("StepSolverOptions.initial_trust_region_radius must be finite and > 0");
  if (lm_ == nullptr || !lm_->Fits(step)) {
    lm_.reset();  // the old problem's blocks point into its own storage only
    lm_ = NeedsTermTable(step) ? std::make_unique<LmProblem>(elements_, step)
                               : std::make_unique<LmProblem>(*elements_, step);
  }
  lm_->Update(step, *work);
  if (lm_->problem()->NumResidualBlocks() == 0 || options.lm_max_iterations == 0) {
    out.message = lm_->problem()->NumResidualBlocks() == 0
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
  solver_options.max_num_iterations = options.lm_max_iterations;
  solver_options.initial_trust_region_radius = std::clamp(out.radius, 1e-6, 1e12);
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.num_threads = ResolveThreads(options.threads);
  solver_options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, lm_->problem(), &summary);
  out.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);
  out.message = summary.BriefReport();
  if (!summary.iterations.empty()) out.radius = summary.iterations.back().trust_region_radius;
  out.failed = summary.termination_type == ceres::USER_FAILURE ||
               (summary.termination_type == ceres::FAILURE && !summary.IsSolutionUsable());
  out.mask_changed = lm_->mask_changed();
  *work = lm_->y();
  return out;
}

DeformationSolver::Outcome DeformationSolver::SolveLbfgs(const DeformationStep& step,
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
  auto* function = new StepGradientFunction(internal::StepTerms(elements_, step),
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
      lm ? SolveLevenbergMarquardt(step, options, &work) : SolveLbfgs(step, options, &work);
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
