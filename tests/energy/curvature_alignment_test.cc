#include "libmatch/energy/curvature_alignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "energy_test_util.h"
#include "libmatch/energy/deformation_step.h"
#include "libmatch/eval/curvature_feature.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/surface_map.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

using testing::GradientCheckError;
using testing::RandomPoint;

double Term(const Eigen::Vector3d& anchor, const Eigen::Vector3d& direction, double slide,
            double weight, const Eigen::Vector3d& y) {
  double r = 0.0;
  EXPECT_TRUE(CurvatureAlignmentResidual(anchor, direction, slide, weight)(y.data(), &r));
  return 0.5 * r * r;
}

TEST(CurvatureAlignment, UnclampedItIsTheLinearModelsTerm) {
  // κ m (h + g·(y − a) − H)² with s = −(h − H)/|g|.
  std::mt19937 rng(51);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d a = RandomPoint(rng), g = RandomPoint(rng, 3.0), y = RandomPoint(rng);
    const double h = 0.7, H = -0.4, kappa_m = 2.5;
    const double linear = h + g.dot(y - a) - H;
    EXPECT_NEAR(Term(a, g.normalized(), -(h - H) / g.norm(), kappa_m * g.squaredNorm(), y),
                kappa_m * linear * linear, 1e-12 * (1 + kappa_m * linear * linear));
  }
  // Zero where y sits at the slide along ĝ, whatever its offset across ĝ.
  const Eigen::Vector3d a(1, 2, 3), d(0, 1, 0);
  EXPECT_NEAR(Term(a, d, 0.3, 4.0, a + Eigen::Vector3d(5, 0.3, -2)), 0.0, 1e-24);
  EXPECT_NEAR(Term(a, d, 0.3, 4.0, a), 4.0 * 0.09, 1e-14);
}

TEST(CurvatureAlignment, GradientCheck) {
  std::mt19937 rng(52);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d a = RandomPoint(rng), d = RandomPoint(rng).normalized(),
                          y = RandomPoint(rng);
    std::string log;
    EXPECT_LT(
        GradientCheckError(CurvatureAlignmentResidual::Create(a, d, 0.2, 3.0), {y.data()}, &log),
        1e-5)
        << log;
  }
}

// On a flat sheet whose other surface is the sheet itself (P the identity) with H̃ = c·x, the
// alignment alone (no elastic energy, no mismatch) moves each vertex along ĝ = x̂ by its slide
// −(H̃(a_i) − H_i)/|g|, clamped to ±ρ — on either solver path — and leaves the others.
TEST(CurvatureAlignment, MovesAVertexAlongTheGradientByTheClampedSlide) {
  const TriangleMesh sheet = MakeGrid(3, 3);
  const int n = sheet.num_vertices();
  const double c = 2.0, rho = 0.1;
  const Eigen::VectorXd other = c * sheet.V().col(0);  // H̃
  Eigen::VectorXd own = other;                         // H: offsets of 0.1 and 0.5 on two vertices
  own(4) += c * 0.05;                                  // slide +0.05 (unclamped)
  own(7) -= c * 0.25;                                  // slide −0.25, clamped to −0.1
  Eigen::VectorXi identity(n);
  for (int i = 0; i < n; ++i) identity(i) = i;
  const SurfaceMap P = SurfaceMap::FromVertexMap(identity, sheet.F());
  const Eigen::MatrixX3d G = FeatureGradients(sheet, other);
  DeformationStep step;
  step.rest = &sheet;
  step.elastic.alpha = 0.0;
  step.elastic.eta = 0.0;
  step.anchors = P.Apply(sheet.V(), sheet.F());
  step.curvature_alignment_weight = 10.0;
  step.curvature_gradients.resize(n, 3);
  step.curvature_slides.resize(n);
  const Eigen::VectorXd pulled = P.Apply(Eigen::MatrixXd(other), sheet.F()).col(0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d g = G.row(P[i].face).transpose();
    step.curvature_gradients.row(i) = g.transpose();
    step.curvature_slides(i) = std::clamp(-(pulled(i) - own(i)) / g.norm(), -rho, rho);
  }
  EXPECT_NEAR(step.curvature_slides(4), 0.05, 1e-12);
  EXPECT_EQ(step.curvature_slides(7), -rho);
  const StepEnergies at_start = EvaluateStep(step, sheet.V());
  EXPECT_NEAR(
      at_start.curvature_alignment,
      10.0 * c * c * (sheet.vertex_mass()(4) * 0.05 * 0.05 + sheet.vertex_mass()(7) * rho * rho),
      1e-12);
  EXPECT_EQ(at_start.total, at_start.curvature_alignment);
  for (SolverPath path : {SolverPath::kLevenbergMarquardt, SolverPath::kLbfgs}) {
    StepSolverOptions options;
    options.path = path;
    options.lm_max_iterations = 20;
    options.threads = 1;
    Vertices Y = sheet.V();
    const StepReport report = SolveStep(step, options, &Y);
    ASSERT_TRUE(report.success) << report.message;
    EXPECT_LT(report.final.curvature_alignment, 1e-12 * at_start.curvature_alignment);
    for (int i = 0; i < n; ++i) {
      const Eigen::RowVector3d expected =
          sheet.V().row(i) + Eigen::RowVector3d(step.curvature_slides(i), 0, 0);
      EXPECT_LT((Y.row(i) - expected).norm(), 1e-6) << "vertex " << i;
    }
  }
  // Off (weight 0), and a bad weight or shapes are named.
  DeformationStep off = step;
  off.curvature_alignment_weight = 0.0;
  EXPECT_EQ(EvaluateStep(off, sheet.V()).curvature_alignment, 0.0);
  DeformationStep bad = step;
  bad.curvature_slides.resize(3);
  EXPECT_THROW(EvaluateStep(bad, sheet.V()), InputError);
  bad = step;
  bad.curvature_gradients.resize(2, 3);
  EXPECT_THROW(EvaluateStep(bad, sheet.V()), InputError);
  bad = step;
  bad.curvature_alignment_weight = -1.0;
  EXPECT_THROW(EvaluateStep(bad, sheet.V()), InputError);
}

}  // namespace
}  // namespace libmatch
