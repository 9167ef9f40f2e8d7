// The paper's own small experiments as tests (Fig. 6 bottom and Fig. 7), run on meshes made in
// code.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <random>

#include "libmatch/energy/deformation_energy.h"
#include "libmatch/energy/deformation_step.h"
#include "libmatch/mesh/generators.h"

namespace libmatch {
namespace {

double MaxRelativeEdgeError(const TriangleMesh& rest, const Vertices& Y) {
  double worst = 0;
  for (int e = 0; e < rest.num_edges(); ++e) {
    const int a = rest.edges()(e, 0), b = rest.edges()(e, 1);
    const double l = (rest.V().row(a) - rest.V().row(b)).norm();
    worst = std::max(worst, std::abs((Y.row(a) - Y.row(b)).norm() - l) / l);
  }
  return worst;
}

// RMS distance after the best orthogonal map + translation (Kabsch without the det fix-up).
// Reflections are allowed on purpose: W_def cannot tell a shape from its mirror image (both the
// membrane density and cos θ are invariant under reflections, paper §7), and from a flat start
// the mirrored cap is as likely as the original.
double RigidResidual(const Vertices& X, const Vertices& Y) {
  const Eigen::RowVector3d cx = X.colwise().mean(), cy = Y.colwise().mean();
  const Eigen::MatrixX3d A = X.rowwise() - cx, B = Y.rowwise() - cy;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(B.transpose() * A,
                                        Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();  // B ≈ A Rᵀ
  return std::sqrt((A * R.transpose() - B).rowwise().squaredNorm().mean());
}

// The upper half (z > 0) of an ellipsoid with semi-axes 1, 0.8, 0.6: a disc-like curved shell.
TriangleMesh EllipsoidCap() {
  const TriangleMesh sphere = MakeIcosphere(2);
  Vertices V = sphere.V();
  V.col(1) *= 0.8;
  V.col(2) *= 0.6;
  std::vector<int> id(V.rows(), -1), kept;
  std::vector<Eigen::RowVector3i> faces;
  for (int f = 0; f < sphere.num_faces(); ++f) {
    const Eigen::RowVector3i face = sphere.F().row(f);
    if (V(face[0], 2) > 0 && V(face[1], 2) > 0 && V(face[2], 2) > 0) faces.push_back(face);
  }
  for (auto& face : faces)
    for (int k = 0; k < 3; ++k) {
      if (id[face[k]] < 0) {
        id[face[k]] = static_cast<int>(kept.size());
        kept.push_back(face[k]);
      }
      face[k] = id[face[k]];
    }
  Vertices W(kept.size(), 3);
  for (size_t i = 0; i < kept.size(); ++i) W.row(i) = V.row(kept[i]);
  Faces F(faces.size(), 3);
  for (size_t f = 0; f < faces.size(); ++f) F.row(f) = faces[f];
  return TriangleMesh(W, F);
}

// Fig. 6 bottom: from a copy squashed flat (z = 0 plus noise of 1% of the bounding-box diagonal
// in z), minimising W_def alone with η = 1e-5 and then η = 1e-3 restores the rest shape up to a
// rigid motion (and possibly a reflection, see RigidResidual). Measured (seeds 1–3, LM): largest
// edge-length error 7.5e-13 … 3.7e-9, far inside the 1e-3. α = 1: what matters is η/α, and
// at α = 20 the same η is 20× weaker relative to the membrane and the second stage stalls in a
// dented state (edge error 0.05 measured). A closed surface squashed flat (both sheets on top of
// each other) is not used: there a noisy start often ends in a dented local minimum (edge errors
// ~0.1 in 4 of 5 seeds we tried).
TEST(PaperFigure6, CollapsedShellIsRestoredUpToRigidMotion) {
  const TriangleMesh rest = EllipsoidCap();
  const double diagonal = rest.bounding_box_diagonal();
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> noise(-0.01 * diagonal, 0.01 * diagonal);
    Vertices Y = rest.V();
    for (int i = 0; i < Y.rows(); ++i) Y(i, 2) = noise(rng);
    const double collapsed_error = MaxRelativeEdgeError(rest, Y);
    DeformationStep step;
    step.rest = &rest;
    step.elastic.alpha = 1.0;
    StepSolverOptions options;
    options.path = SolverPath::kLevenbergMarquardt;
    options.lm_max_iterations = 1000;
    for (double eta : {1e-5, 1e-3}) {
      step.elastic.eta = eta;
      const StepReport report = SolveStep(step, options, &Y);
      ASSERT_TRUE(report.success) << report.message;
    }
    std::printf("seed %u: edge error %.3g -> %.3g, rigid residual %.3g\n", seed, collapsed_error,
                MaxRelativeEdgeError(rest, Y), RigidResidual(rest.V(), Y));
    EXPECT_GT(collapsed_error, 0.3);
    EXPECT_LT(MaxRelativeEdgeError(rest, Y), 1e-3) << "seed " << seed;
    EXPECT_LT(RigidResidual(rest.V(), Y), 1e-3 * diagonal) << "seed " << seed;
  }
}

// Fig. 7: the flat source [0,2]×[0,1] matched to the flat unit square with the injective model
// (α = 10), alternating the exact projection onto the square (clamp x, y to [0,1], z = 0) with
// Y-steps, from the source plus z-noise of at most 1%. 60 outer iterations, 20×10 grid.
struct Figure7Result {
  double z_extent, membrane, area_ratio;
};

Figure7Result RunFigure7(double eta, double beta) {
  const TriangleMesh rest = MakeGrid(20, 10, 2.0, 1.0);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  Vertices Y = rest.V();
  for (int i = 0; i < Y.rows(); ++i) Y(i, 2) = noise(rng);
  DeformationStep step;
  step.rest = &rest;
  step.elastic.alpha = 10;
  step.elastic.eta = eta;
  step.beta = beta;
  StepSolverOptions options;
  options.lm_max_iterations = 10;  // each step near its minimum: the figure shows optima
  for (int outer = 0; outer < 60; ++outer) {
    Vertices anchors = Y;
    for (int i = 0; i < anchors.rows(); ++i) {
      anchors(i, 0) = std::clamp(anchors(i, 0), 0.0, 1.0);
      anchors(i, 1) = std::clamp(anchors(i, 1), 0.0, 1.0);
      anchors(i, 2) = 0.0;
    }
    step.anchors = anchors;
    const StepReport report = SolveStep(step, options, &Y);
    EXPECT_TRUE(report.success) << report.message;
    options.initial_trust_region_radius = report.trust_region_radius;  // as a driver would
  }
  const DeformationEnergies e = DeformationEnergy(rest, Y, step.elastic);
  return {Y.col(2).maxCoeff() - Y.col(2).minCoeff(), e.membrane,
          TriangleMesh(Y, rest.F()).total_area() / rest.total_area()};
}

TEST(PaperFigure7, SmallBendingWeightGivesABentIsometry) {
  // Measured: z extent 0.269, W_mem 1.3e-5, area ratio 0.9996. Thresholds: a z extent 10× the
  // initial noise, W_mem 1000× below the uniform compression's (≈ 0.95, next test), area kept.
  const Figure7Result r = RunFigure7(1e-4, 1.0);
  std::printf("eta 1e-4, beta 1: z extent %.4g, W_mem %.4g, area ratio %.4f\n", r.z_extent,
              r.membrane, r.area_ratio);
  EXPECT_GT(r.z_extent, 0.1);
  EXPECT_LT(r.membrane, 1e-3);
  EXPECT_GT(r.area_ratio, 0.99);
}

TEST(PaperFigure7, LargeBendingWeightGivesAFlatUniformCompression) {
  // β = 1e4 instead of the paper's 100: in these units, at α = 10 the uniform compression costs
  // α·W_mem ≈ 9.5 while a flat state overhanging the square costs ≈ 3.2 at β = 100 (measured:
  // x extent 1.53, area ratio 0.82), so β = 100 does not reach the compressed regime here.
  // Measured at β = 1e4: z extent 0.0069 (the start's noise spans 0.02), area ratio 0.523,
  // W_mem 1.2 (analytic value of the exact ½-compression: 0.954). Thresholds: z extent below
  // 1/20 of the bent case's, area ratio ½ within 0.1, W_mem of the compression's order.
  const Figure7Result r = RunFigure7(10.0, 1e4);
  std::printf("eta 10, beta 1e4: z extent %.4g, W_mem %.4g, area ratio %.4f\n", r.z_extent,
              r.membrane, r.area_ratio);
  EXPECT_LT(r.z_extent, 0.0125);
  EXPECT_NEAR(r.area_ratio, 0.5, 0.1);
  EXPECT_GT(r.membrane, 0.5);
}

}  // namespace
}  // namespace libmatch
