#include "libmatch/eval/curvature.h"

#include <gtest/gtest.h>

#include <cmath>

#include "libmatch/mesh/generators.h"

namespace libmatch {
namespace {

SurfaceMap Identity(const TriangleMesh& m) {
  return SurfaceMap::FromVertexMap(
      Eigen::VectorXi::LinSpaced(m.num_vertices(), 0, m.num_vertices() - 1), m.F());
}

TEST(MeanCurvature, SphereOfRadiusRHasCurvatureOneOverR) {
  // The icosphere's vertices lie on the sphere; the cotangent formula's error shrinks with the
  // edge length h like O(h²). Measured relative errors: subdivision 3 → 0.27 %, 4 → 0.07 %.
  for (const double r : {0.5, 2.0}) {
    const Eigen::VectorXd H3 = MeanCurvature(MakeIcosphere(3, r));
    const Eigen::VectorXd H4 = MeanCurvature(MakeIcosphere(4, r));
    const double err3 = (H3.array() * r - 1.0).abs().maxCoeff();
    const double err4 = (H4.array() * r - 1.0).abs().maxCoeff();
    EXPECT_LT(err3, 5e-3) << "r = " << r;
    EXPECT_LT(err4, 1.5e-3) << "r = " << r;
    EXPECT_LT(err4, err3) << "refinement must reduce the error";
  }
}

TEST(MeanCurvature, FlatGridHasZeroCurvatureIncludingBoundary) {
  const Eigen::VectorXd H = MeanCurvature(MakeGrid(6, 4));
  EXPECT_LT(H.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MeanCurvature, ReversedOrientationFlipsTheSign) {
  const TriangleMesh sphere = MakeIcosphere(2);
  Faces F = sphere.F();
  F.col(1).swap(F.col(2));
  const Eigen::VectorXd H = MeanCurvature(sphere);
  const Eigen::VectorXd Hr = MeanCurvature(TriangleMesh(sphere.V(), F));
  EXPECT_LT((H + Hr).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(H.minCoeff(), 0.0);
}

TEST(MeanCurvatureError, IdentityIsZeroAndScaleDoesNotMatter) {
  const TriangleMesh sphere = MakeIcosphere(2);
  EXPECT_LT(MeanCurvatureError(sphere, sphere, Identity(sphere)), 1e-12);
  // Source of radius 1, target of radius 3 with the same connectivity: at unit area they coincide.
  const TriangleMesh big = MakeIcosphere(2, 3.0);
  EXPECT_LT(MeanCurvatureError(sphere, big, Identity(sphere)), 1e-12);
}

TEST(MeanCurvatureError, DetectsAStretchedTarget) {
  const TriangleMesh sphere = MakeIcosphere(2);
  Vertices V = sphere.V();
  V.col(2) *= 2.5;  // an ellipsoid: curvature differs from the sphere's
  const TriangleMesh ellipsoid(V, sphere.F());
  const double e = MeanCurvatureError(sphere, ellipsoid, Identity(sphere));
  // Independent check of the formula: recompute from the two curvature fields.
  const Eigen::VectorXd H = MeanCurvature(sphere) * std::sqrt(sphere.total_area());
  const Eigen::VectorXd Ht = MeanCurvature(ellipsoid) * std::sqrt(ellipsoid.total_area());
  const Eigen::VectorXd m = sphere.vertex_mass() / sphere.total_area();
  const double expected = std::sqrt((m.array() * (Ht - H).array().square()).sum());
  EXPECT_GT(e, 0.1);
  EXPECT_NEAR(e, expected, 1e-12);
}

}  // namespace
}  // namespace libmatch
