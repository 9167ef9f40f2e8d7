#include "libmatch/energy/deformation_step.h"

#include <ceres/solver.h>
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "libmatch/energy/deformation_energy.h"
#include "libmatch/energy/internal/step_gradient_function.h"
#include "libmatch/energy/internal/step_terms.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

Vertices Jitter(const Vertices& V, double amount, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, amount);
  Vertices out = V;
  for (int i = 0; i < out.rows(); ++i)
    for (int k = 0; k < 3; ++k) out(i, k) += n(rng);
  return out;
}

// A small bijective Y-step with every term active, far from its minimum.
struct Fixture {
  explicit Fixture(unsigned seed, BendingModel model = BendingModel::kCosine) : rng(seed) {
    const TriangleMesh sphere = MakeIcosphere(1);
    rest = TriangleMesh(Jitter(sphere.V(), 0.05, rng), sphere.F());
    step.rest = &rest;
    step.elastic.bending = model;
    step.elastic.eta = 0.5;  // large enough that bending matters in the checks
    step.beta = 3.0;
    step.anchors = Jitter(rest.V(), 0.1, rng);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<SurfacePoint> rows;
    for (int j = 0; j < 30; ++j) {
      SurfacePoint p;
      p.face = static_cast<int>(u(rng) * rest.num_faces()) % rest.num_faces();
      const double a = u(rng), b = u(rng) * (1 - a);
      p.bary = Eigen::Vector3d(a, b, 1 - a - b);
      rows.push_back(p);
    }
    reverse = SurfaceMap(rows);
    step.gamma = 2.0;
    step.reverse_map = &reverse;
    step.reverse_targets = Jitter(reverse.Apply(rest.V(), rest.F()), 0.1, rng);
    step.reverse_mass = Eigen::VectorXd::Constant(30, 0.1) + 0.05 * Eigen::VectorXd::Random(30);
    Y = Jitter(rest.V(), 0.15, rng);
  }
  // The optional terms on top: the fold penalty against random normals (so some triangles face
  // away and the term acts), three landmark anchors, the mismatch's tangential relaxation and the
  // curvature alignment (random gradients, two of them zero: those vertices have no term).
  void AddOptionalTerms() {
    step.elastic.fold_weight = 2.0;
    step.elastic.fold_margin = 0.1;
    step.fold_normals.resize(rest.num_faces(), 3);
    for (int f = 0; f < rest.num_faces(); ++f)
      step.fold_normals.row(f) = Jitter(Vertices::Zero(1, 3), 1.0, rng).row(0).normalized();
    step.landmark_vertices = {0, 5, 9};
    step.landmark_positions = Jitter(Vertices::Zero(3, 3), 1.0, rng);
    step.landmark_weight = 5.0;
    step.elastic.mismatch_tangential = 0.2;
    step.anchor_normals =
        Jitter(Vertices::Zero(rest.num_vertices(), 3), 1.0, rng).rowwise().normalized();
    step.curvature_alignment_weight = 0.7;
    step.curvature_gradients = Jitter(Vertices::Zero(rest.num_vertices(), 3), 2.0, rng);
    step.curvature_gradients.row(1).setZero();
    step.curvature_gradients.row(8).setZero();
    step.curvature_slides = Jitter(Vertices::Zero(rest.num_vertices(), 3), 0.1, rng).col(0);
  }
  std::mt19937 rng;
  TriangleMesh rest;
  SurfaceMap reverse;
  DeformationStep step;
  Vertices Y;
};

// The step variants the consistency checks run over: both bending models, the harmonic model and
// the optional terms with either deformation energy.
std::vector<Fixture> Variants(unsigned seed) {
  std::vector<Fixture> out;
  out.emplace_back(seed, BendingModel::kCosine);
  out.emplace_back(seed, BendingModel::kDiscreteShells);
  out.emplace_back(seed);
  out.back().step.elastic.model = DeformationModel::kHarmonic;
  out.emplace_back(seed);
  out.back().AddOptionalTerms();
  out.emplace_back(seed);
  out.back().step.elastic.model = DeformationModel::kHarmonic;
  out.back().AddOptionalTerms();
  for (Fixture& f : out) f.step.rest = &f.rest;  // the copies' own rest meshes
  for (Fixture& f : out) f.step.reverse_map = &f.reverse;
  return out;
}

TEST(DeformationStep, FirstOrderGradientMatchesCentralDifferences) {
  for (Fixture& f : Variants(21)) {
    internal::StepGradientFunction function(f.step, 2);
    function.RefreshAdmissible(f.Y.data());
    const int n = function.NumParameters();
    std::vector<double> gradient(n);
    double cost;
    ASSERT_TRUE(function.Evaluate(f.Y.data(), &cost, gradient.data()));
    EXPECT_NEAR(cost, EvaluateStep(f.step, f.Y).total, 1e-12 * cost);
    double max_g = 0, max_error = 0;
    Vertices y = f.Y;
    for (int i = 0; i < n; ++i) {
      const double h = 1e-6, saved = y.data()[i];
      double plus, minus;
      y.data()[i] = saved + h;
      function.Evaluate(y.data(), &plus, nullptr);
      y.data()[i] = saved - h;
      function.Evaluate(y.data(), &minus, nullptr);
      y.data()[i] = saved;
      max_error = std::max(max_error, std::abs((plus - minus) / (2 * h) - gradient[i]));
      max_g = std::max(max_g, std::abs(gradient[i]));
    }
    EXPECT_LT(max_error, 1e-6 * max_g) << "max |g| " << max_g;
  }
}

TEST(DeformationStep, LeastSquaresFormAgreesWithScalarForm) {
  for (Fixture& f : Variants(22)) {
    const internal::StepTerms terms(f.step);
    Vertices y = f.Y;
    ceres::Problem problem;
    const std::vector<char> mask = AdmissibleHinges(*terms.elements, y.data());
    internal::AddResidualBlocks(terms, y.data(), &mask, &problem);
    double cost;
    std::vector<double> lm_gradient;
    ceres::Problem::EvaluateOptions options;
    for (int i = 0; i < y.rows(); ++i) options.parameter_blocks.push_back(y.data() + 3 * i);
    ASSERT_TRUE(problem.Evaluate(options, &cost, nullptr, &lm_gradient, nullptr));
    const StepEnergies e = EvaluateStep(f.step, f.Y);
    EXPECT_NEAR(cost, e.total, 1e-12 * e.total);
    if (f.step.landmark_weight > 0.0) {
      EXPECT_GT(e.fold, 0.0);
      EXPECT_GT(e.landmarks, 0.0);
      EXPECT_GT(e.curvature_alignment, 0.0);
    }
    if (f.step.elastic.model == DeformationModel::kHarmonic) {
      EXPECT_EQ(e.bending, 0.0);
    }
    internal::StepGradientFunction function(f.step, 1);
    function.RefreshAdmissible(f.Y.data());
    std::vector<double> gradient(function.NumParameters());
    double first_order_cost;
    ASSERT_TRUE(function.Evaluate(f.Y.data(), &first_order_cost, gradient.data()));
    double max_g = 0, max_diff = 0;
    for (size_t i = 0; i < gradient.size(); ++i) {
      max_g = std::max(max_g, std::abs(gradient[i]));
      max_diff = std::max(max_diff, std::abs(gradient[i] - lm_gradient[i]));
    }
    EXPECT_LT(max_diff, 1e-11 * max_g);
  }
}

TEST(DeformationStep, LevenbergMarquardtIsBitIdenticalForAnyThreadCount) {
  std::mt19937 rng(29);
  const TriangleMesh sphere = MakeIcosphere(4);
  DeformationStep step;
  step.rest = &sphere;
  step.beta = 10;
  step.anchors = Jitter(sphere.V(), 0.01, rng);
  const Vertices Y0 = Jitter(sphere.V(), 0.02, rng);
  StepSolverOptions options;
  options.path = SolverPath::kLevenbergMarquardt;
  options.linear_solver = StepSolverOptions::LinearSolver::kConjugateGradients;
  options.lm_max_iterations = 3;
  Vertices reference;
  for (int threads : {1, 2, 3}) {
    options.threads = threads;
    Vertices Y = Y0;
    const StepReport report = SolveStep(step, options, &Y);
    ASSERT_TRUE(report.success) << report.message;
    ASSERT_GT(report.iterations, 0);
    if (threads == 1) {
      reference = Y;
      EXPECT_NE(Y, Y0);
      continue;
    }
    EXPECT_TRUE(Y == reference) << threads << " threads";
  }
}

// Residuals and Jacobian (dense, #residuals×#parameters) of a problem on the blocks of y.
void EvaluateProblem(ceres::Problem* problem, Vertices* y, std::vector<double>* residuals,
                     ceres::CRSMatrix* jacobian) {
  ceres::Problem::EvaluateOptions options;
  for (int i = 0; i < y->rows(); ++i) options.parameter_blocks.push_back(y->data() + 3 * i);
  double cost = 0;
  ASSERT_TRUE(problem->Evaluate(options, &cost, residuals, nullptr, jacobian));
}

TEST(DeformationStep, StoredBlocksSkipOnlyTheirJacobiansWhenAsked) {
  for (Fixture& f : Variants(31)) {
    const internal::StepTerms terms(f.step);
    Vertices y = f.Y;
    const std::vector<char> mask = AdmissibleHinges(*terms.elements, y.data());
    ceres::Problem owning;
    internal::AddResidualBlocks(terms, y.data(), &mask, &owning);
    ceres::Problem::Options options;
    options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    bool residuals_only = false;
    internal::BlockStorage storage(&residuals_only);
    ceres::Problem stored(options);
    internal::AddResidualBlocks(terms, y.data(), &mask, &stored, &storage);
    std::vector<double> r_owning, r_stored, r_skipped;
    ceres::CRSMatrix J_owning, J_stored, J_skipped;
    EvaluateProblem(&owning, &y, &r_owning, &J_owning);
    EvaluateProblem(&stored, &y, &r_stored, &J_stored);
    residuals_only = true;
    EvaluateProblem(&stored, &y, &r_skipped, &J_skipped);
    EXPECT_EQ(r_stored, r_owning);
    // The membrane's Jacobian is its own (through the Gram entries): autodiff's to round-off.
    EXPECT_EQ(J_stored.cols, J_owning.cols);
    ASSERT_EQ(J_stored.values.size(), J_owning.values.size());
    double scale = 0.0, max_diff = 0.0;
    for (size_t i = 0; i < J_owning.values.size(); ++i) {
      scale = std::max(scale, std::abs(J_owning.values[i]));
      max_diff = std::max(max_diff, std::abs(J_stored.values[i] - J_owning.values[i]));
    }
    EXPECT_LT(max_diff, 1e-13 * scale);
    EXPECT_EQ(r_skipped, r_owning);  // bit for bit: the residuals without derivatives
    ASSERT_EQ(J_skipped.values.size(), J_owning.values.size());
    for (double v : J_skipped.values) ASSERT_EQ(v, 0.0);
  }
}

// The solver skips the Jacobian Ceres evaluates after the last allowed iteration; the result must
// be bit-identical to a plain Ceres solve of the same cost functions that computes it.
TEST(DeformationStep, SkippedFinalJacobianLeavesTheSolveUnchanged) {
  Fixture f(37);
  f.step.elastic.eta = 0.0;  // no admissible mask to refresh: a plain solve is the same problem
  StepSolverOptions options;
  options.linear_solver = StepSolverOptions::LinearSolver::kConjugateGradients;
  for (int iterations : {1, 2, 3}) {
    options.lm_max_iterations = iterations;
    Vertices Y = f.Y;
    const StepReport report = SolveStep(f.step, options, &Y);
    ASSERT_TRUE(report.success) << report.message;
    ASSERT_EQ(report.iterations, iterations);

    const internal::StepTerms terms(f.step);
    Vertices y = f.Y;
    ceres::Problem::Options problem_options;  // the same cost functions, never skipping
    problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    const bool never = false;
    internal::BlockStorage storage(&never);
    ceres::Problem problem(problem_options);
    internal::AddResidualBlocks(terms, y.data(), nullptr, &problem, &storage);
    ceres::Solver::Options plain;
    plain.linear_solver_type = ceres::CGNR;
    plain.preconditioner_type = ceres::JACOBI;
    plain.min_linear_solver_iterations = 0;
    plain.max_linear_solver_iterations = options.max_linear_iterations;
    plain.max_num_iterations = iterations;
    plain.initial_trust_region_radius = options.initial_trust_region_radius;
    plain.gradient_tolerance = options.gradient_tolerance;
    plain.function_tolerance = options.function_tolerance;
    plain.num_threads = 1;
    plain.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(plain, &problem, &summary);
    EXPECT_TRUE(Y == y) << iterations << " iterations";
  }
}

TEST(DeformationStep, CholeskyStepRestoresTheOpenMpSetting) {
  // The sparse Cholesky path runs CHOLMOD's OpenMP regions inline (inline_openmp_regions.h) and
  // must leave the caller's max-active-levels as it was.
  using Setter = void (*)(int);
  using Getter = int (*)();
  const auto set = reinterpret_cast<Setter>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
  const auto get = reinterpret_cast<Getter>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
  if (set == nullptr || get == nullptr)
    GTEST_SKIP() << "no OpenMP runtime loaded (CHOLMOD without OpenMP)";
  const int before = get();
  set(3);
  Fixture f(30);
  StepSolverOptions options;
  options.linear_solver = StepSolverOptions::LinearSolver::kSparseCholesky;
  Vertices Y = f.Y;
  const StepReport report = SolveStep(f.step, options, &Y);
  const int after = get();
  set(before);
  ASSERT_TRUE(report.success) << report.message;
  EXPECT_GT(report.iterations, 0);
  EXPECT_EQ(after, 3);
}

TEST(DeformationStep, EvaluationIsBitIdenticalForAnyThreadCount) {
  // Big enough for several chunks of every kind.
  std::mt19937 rng(23);
  const TriangleMesh sphere = MakeIcosphere(4);
  DeformationStep step;
  step.rest = &sphere;
  step.beta = 10;
  step.anchors = Jitter(sphere.V(), 0.01, rng);
  const Vertices Y = Jitter(sphere.V(), 0.02, rng);
  std::vector<double> reference;
  double reference_cost = 0;
  for (int threads : {1, 2, 3, 7}) {
    internal::StepGradientFunction function(step, threads);
    function.RefreshAdmissible(Y.data());
    std::vector<double> gradient(function.NumParameters());
    double cost;
    ASSERT_TRUE(function.Evaluate(Y.data(), &cost, gradient.data()));
    if (reference.empty()) {
      reference = gradient;
      reference_cost = cost;
      continue;
    }
    EXPECT_EQ(cost, reference_cost) << threads << " threads";
    EXPECT_EQ(gradient, reference) << threads << " threads";
  }
}

TEST(DeformationStep, BothSolverPathsReachTheSameMinimum) {
  std::vector<Fixture> fixtures = Variants(24);
  for (int variant : {0, 4}) {  // the elastic model; harmonic with the optional terms
    Fixture& f = fixtures[variant];
    StepSolverOptions lm;
    lm.path = SolverPath::kLevenbergMarquardt;
    lm.lm_max_iterations = 200;
    lm.function_tolerance = 1e-15;
    lm.gradient_tolerance = 1e-14;
    StepSolverOptions lbfgs = lm;
    lbfgs.path = SolverPath::kLbfgs;
    lbfgs.max_iterations = 20000;
    Vertices y_lm = f.Y, y_lbfgs = f.Y;
    const StepReport a = SolveStep(f.step, lm, &y_lm);
    const StepReport b = SolveStep(f.step, lbfgs, &y_lbfgs);
    ASSERT_TRUE(a.success) << a.message;
    ASSERT_TRUE(b.success) << b.message;
    std::printf("LM: %d it, %.15g  L-BFGS: %d it, %.15g  (from %.6g)\n", a.iterations,
                a.final.total, b.iterations, b.final.total, a.initial.total);
    EXPECT_LT(a.final.total, 0.5 * a.initial.total);
    EXPECT_NEAR(a.final.total, b.final.total, 1e-6 * a.final.total)
        << "LM " << a.message << "\nL-BFGS " << b.message;
    // The same minimiser, not only the same value.
    EXPECT_LT((y_lm - y_lbfgs).cwiseAbs().maxCoeff(), 1e-3);
    // The report's energies are the step's energies at the returned Y.
    const StepEnergies check = EvaluateStep(f.step, y_lm);
    EXPECT_DOUBLE_EQ(check.total, a.final.total);
    EXPECT_NEAR(check.total,
                check.membrane + check.bending + check.mismatch + check.reversibility + check.fold +
                    check.landmarks + check.curvature_alignment,
                1e-12 * check.total);
    EXPECT_GT(a.iterations, 0);
    EXPECT_GT(b.iterations, a.iterations);
  }
}

TEST(DeformationStep, ConjugateGradientStepsReachTheCholeskyMinimum) {
  Fixture f(28);
  StepSolverOptions cholesky;
  cholesky.lm_max_iterations = 200;
  cholesky.function_tolerance = 1e-15;
  cholesky.gradient_tolerance = 1e-14;
  StepSolverOptions cg = cholesky;
  cg.linear_solver = StepSolverOptions::LinearSolver::kConjugateGradients;
  cg.max_linear_iterations = 200;
  cg.lm_max_iterations = 500;
  Vertices a = f.Y, b = f.Y;
  const StepReport ra = SolveStep(f.step, cholesky, &a);
  const StepReport rb = SolveStep(f.step, cg, &b);
  ASSERT_TRUE(ra.success && rb.success) << ra.message << "\n" << rb.message;
  EXPECT_NEAR(rb.final.total, ra.final.total, 1e-6 * ra.final.total) << rb.message;
}

TEST(DeformationStep, CollapsedStartStaysFinite) {
  // Every vertex flattened onto a plane, some coincident: degenerate triangles everywhere.
  Fixture f(25);
  Vertices flat = f.rest.V();
  flat.col(2).setZero();
  for (int i = 0; i < flat.rows(); i += 5) flat.row(i) = flat.row(0);
  for (SolverPath path : {SolverPath::kLevenbergMarquardt, SolverPath::kLbfgs}) {
    Vertices y = flat;
    StepSolverOptions options;
    options.path = path;
    const StepReport r = SolveStep(f.step, options, &y);
    EXPECT_TRUE(std::isfinite(r.initial.total));
    EXPECT_TRUE(y.allFinite());
    EXPECT_TRUE(r.success) << r.message;
    EXPECT_LT(r.final.total, r.initial.total);
    EXPECT_LT(r.initial.admissible_edges, static_cast<int>(f.rest.hinges().size()));
    // Collapsed triangles open up and their hinges re-enter the bending term (mask refreshed).
    EXPECT_GT(r.final.admissible_edges, r.initial.admissible_edges) << r.message;
  }
}

TEST(DeformationStep, LevenbergMarquardtKeepsStepsThatReadmitHinges) {
  // Two vertices of face 0 coincide: its hinges are out of the bending term until the first
  // accepted step opens it. With a large eta the re-admitted hinges cost more than that step
  // saved, so when the mask was swapped inside one Ceres solve, Ceres' best-point test (a cost
  // under the new mask against one under the old) kept the first iterate and threw the later
  // steps away: 3 LM iterations ended at 0.53x the start's energy (SHREC'07 glasses: Y and Ỹ frozen
  // for the first outer iterations). Solved in fixed-mask rounds they reach 0.003x.
  Fixture f(0);
  f.step.elastic.eta = 1e4;
  Vertices start = f.rest.V();
  start.row(f.rest.F()(0, 0)) = start.row(f.rest.F()(0, 1));
  StepSolverOptions options;
  options.path = SolverPath::kLevenbergMarquardt;
  options.lm_max_iterations = 3;
  Vertices y = start;
  const StepReport r = SolveStep(f.step, options, &y);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_GT(r.final.admissible_edges, r.initial.admissible_edges) << r.message;
  EXPECT_LT(r.final.total, 0.1 * r.initial.total) << r.message;
}

TEST(DeformationStep, BadInputIsReportedByName) {
  Fixture f(26);
  auto message_of = [&](const DeformationStep& step, const Vertices& y) -> std::string {
    try {
      EvaluateStep(step, y);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  DeformationStep s = f.step;
  s.rest = nullptr;
  EXPECT_NE(message_of(s, f.Y).find("rest"), std::string::npos);
  s = f.step;
  s.anchors.conservativeResize(5, 3);
  EXPECT_NE(message_of(s, f.Y).find("anchors"), std::string::npos);
  s = f.step;
  s.reverse_mass.resize(3);
  EXPECT_NE(message_of(s, f.Y).find("reverse_mass"), std::string::npos);
  SurfaceMap bad = f.reverse;
  bad[2].face = 10000;
  s = f.step;
  s.reverse_map = &bad;
  EXPECT_NE(message_of(s, f.Y).find("reverse_map"), std::string::npos);
  s = f.step;
  s.elastic.mismatch_tangential = 0.5;  // needs anchor normals
  EXPECT_NE(message_of(s, f.Y).find("anchor_normals"), std::string::npos);
  s.elastic.mismatch_tangential = 0.0;
  EXPECT_NE(message_of(s, f.Y).find("mismatch_tangential"), std::string::npos);
  s = f.step;
  s.elastic.epsilon = 2.0;
  EXPECT_NE(message_of(s, f.Y).find("epsilon"), std::string::npos);
  Vertices nan_y = f.Y;
  nan_y(3, 1) = std::nan("");
  EXPECT_NE(message_of(f.step, nan_y).find("row 3"), std::string::npos);
  EXPECT_THROW(SolveStep(f.step, StepSolverOptions(), &nan_y), InputError);
  EXPECT_TRUE(std::isnan(nan_y(3, 1)));  // untouched
  // Injective model: no reverse data needed.
  s = f.step;
  s.gamma = 0;
  s.reverse_map = nullptr;
  EXPECT_EQ(message_of(s, f.Y), "");
}

TEST(DeformationEnergy, ZeroAtRestAndRigidlyInvariant) {
  std::mt19937 rng(27);
  const TriangleMesh torus = MakeTorus(16, 10);
  const ElasticParams params;
  const DeformationEnergies at_rest = DeformationEnergy(torus, torus.V(), params);
  EXPECT_NEAR(at_rest.membrane, 0.0, 1e-12);
  EXPECT_NEAR(at_rest.bending, 0.0, 1e-24);
  EXPECT_EQ(at_rest.admissible_edges, static_cast<int>(torus.hinges().size()));
  const Vertices Y = Jitter(torus.V(), 0.05, rng);
  const DeformationEnergies a = DeformationEnergy(torus, Y, params);
  const DeformationEnergies b =
      DeformationEnergy(torus, testing::RandomRigidMotion(Y, rng), params);
  EXPECT_GT(a.membrane, 1e-3);
  EXPECT_GT(a.bending, 1e-3);
  EXPECT_NEAR(a.membrane, b.membrane, 1e-10 * a.membrane);
  EXPECT_NEAR(a.bending, b.bending, 1e-10 * a.bending);
  EXPECT_NEAR(a.total, params.alpha * a.membrane + params.eta * a.bending, 1e-12 * a.total);
  // The step with β = γ = 0 is W_def.
  DeformationStep step;
  step.rest = &torus;
  const StepEnergies e = EvaluateStep(step, Y);
  EXPECT_NEAR(e.total, a.total, 1e-12 * a.total);
  EXPECT_EQ(e.mismatch, 0.0);
  EXPECT_EQ(e.reversibility, 0.0);
}

TEST(DeformationEnergy, AdmissibleMaskDropsHingesOfCollapsedTriangles) {
  const TriangleMesh grid = MakeGrid(4, 4);
  Vertices Y = grid.V();
  // Collapse face 0 onto a line: every hinge touching it becomes inadmissible.
  const int a = grid.F()(0, 0), b = grid.F()(0, 1), c = grid.F()(0, 2);
  Y.row(c) = 0.5 * (Y.row(a) + Y.row(b));
  const std::vector<char> mask = AdmissibleHinges(grid, Y);
  int expected = 0;
  for (size_t h = 0; h < grid.hinges().size(); ++h) {
    const Hinge& hinge = grid.hinges()[h];
    // Moving vertex c also changes other faces around c; compute their areas directly.
    auto area = [&](int f) {
      const Eigen::Vector3d p = Y.row(grid.F()(f, 0)), q = Y.row(grid.F()(f, 1)),
                            r = Y.row(grid.F()(f, 2));
      return (q - p).cross(r - p).norm();
    };
    const bool admissible = area(hinge.face0) > 1e-10 * 2 * grid.face_areas()(hinge.face0) &&
                            area(hinge.face1) > 1e-10 * 2 * grid.face_areas()(hinge.face1);
    expected += admissible;
    EXPECT_EQ(mask[h], admissible ? 1 : 0) << "hinge " << h;
  }
  EXPECT_LT(expected, static_cast<int>(grid.hinges().size()));
  EXPECT_EQ(DeformationEnergy(grid, Y, ElasticParams()).admissible_edges, expected);
}

}  // namespace
}  // namespace libmatch
