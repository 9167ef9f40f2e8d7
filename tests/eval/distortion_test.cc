#include "libmatch/eval/distortion.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

// Applies the in-plane linear map A (2×2) to the x, y coordinates of a planar mesh.
Vertices ApplyPlanar(const Vertices& X, const Eigen::Matrix2d& A) {
  Vertices Y = X;
  for (int i = 0; i < X.rows(); ++i)
    Y.row(i).head<2>() = (A * X.row(i).head<2>().transpose()).transpose();
  return Y;
}

// The map that sends grid vertex (i, j) to (nx − i, j): a mirror image x ↦ w − x.
Eigen::VectorXi MirrorVertexMap(int nx, int ny) {
  Eigen::VectorXi m((nx + 1) * (ny + 1));
  const TriangleMesh grid = MakeGrid(nx, ny);
  for (int v = 0; v < m.size(); ++v) {
    const Eigen::RowVector3d p = grid.V().row(v);
    int best = 0;
    double best_d = 1e300;
    for (int u = 0; u < m.size(); ++u) {
      const double d = (grid.V().row(u) - Eigen::RowVector3d(1.0 - p(0), p(1), p(2))).squaredNorm();
      if (d < best_d) best = u, best_d = d;
    }
    m(v) = best;
  }
  return m;
}

TEST(Distortion, IdentityHasNoDistortion) {
  const TriangleMesh sphere = MakeIcosphere(2);
  const Eigen::VectorXd c = ConformalDistortion(sphere.V(), sphere.V(), sphere.F());
  const Eigen::VectorXd a =
      AreaDistortion(sphere.V(), sphere.V(), sphere.F(), sphere.total_area(), sphere.total_area());
  EXPECT_LT(c.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(a.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Distortion, AffineMapMatchesSingularValueClosedForm) {
  const TriangleMesh grid = MakeGrid(6, 5, 1.0, 0.8);
  Eigen::Matrix2d A;
  A << 1.5, 0.4, -0.2, 0.8;
  const Vertices Y = ApplyPlanar(grid.V(), A);
  const Eigen::Vector2d sigma = Eigen::JacobiSVD<Eigen::Matrix2d>(A).singularValues();
  const double conformal = sigma(0) / sigma(1) + sigma(1) / sigma(0) - 2.0;
  const Eigen::VectorXd c = ConformalDistortion(grid.V(), Y, grid.F());
  for (int f = 0; f < c.size(); ++f) EXPECT_NEAR(c(f), conformal, 1e-12) << "face " << f;
  // With equal normalising areas the area ratio is |det A| on every triangle; with the true
  // areas of both meshes (a uniform affine map) it is 0.
  const double area = grid.total_area();
  const Eigen::VectorXd a_raw = AreaDistortion(grid.V(), Y, grid.F(), area, area);
  for (int f = 0; f < a_raw.size(); ++f)
    EXPECT_NEAR(a_raw(f), std::abs(std::log(std::abs(A.determinant()))), 1e-12);
  const Eigen::VectorXd a_unit =
      AreaDistortion(grid.V(), Y, grid.F(), area, area * std::abs(A.determinant()));
  EXPECT_LT(a_unit.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Distortion, UniformScalingAndRigidMotionAreConformal) {
  const TriangleMesh sphere = MakeIcosphere(2);
  std::mt19937 rng(7);
  const Vertices Y = testing::RandomRigidMotion(Vertices(3.7 * sphere.V()), rng);
  EXPECT_LT(ConformalDistortion(sphere.V(), Y, sphere.F()).maxCoeff(), 1e-10);
  // Area distortion at unit area: the scaled copy has 3.7² times the area, so 0 again.
  const TriangleMesh scaled = sphere.WithVertices(Y);
  EXPECT_LT(AreaDistortion(sphere.V(), Y, sphere.F(), sphere.total_area(), scaled.total_area())
                .maxCoeff(),
            1e-10);
}

TEST(Distortion, DegenerateMappedTriangleIsInfinite) {
  const TriangleMesh grid = MakeGrid(2, 2);
  Vertices Y = grid.V();
  Y.col(1).setZero();  // everything collapsed onto the x axis
  EXPECT_TRUE(std::isinf(ConformalDistortion(grid.V(), Y, grid.F())(0)));
  EXPECT_TRUE(std::isinf(AreaDistortion(grid.V(), Y, grid.F(), 1.0, 1.0)(0)));
}

TEST(Distortion, ShapeMismatchIsAnInputError) {
  const TriangleMesh grid = MakeGrid(2, 2);
  EXPECT_THROW(ConformalDistortion(grid.V(), Vertices(grid.V().topRows(3)), grid.F()), InputError);
}

TEST(Orientation, IdentityHasNoFlipsAndMirrorFlipsEverything) {
  const TriangleMesh grid = MakeGrid(5, 4);
  const SurfaceMap identity = SurfaceMap::FromVertexMap(
      Eigen::VectorXi::LinSpaced(grid.num_vertices(), 0, grid.num_vertices() - 1), grid.F());
  const OrientationCheck none = CheckOrientation(grid, grid, identity);
  EXPECT_EQ(none.num_flipped, 0);
  EXPECT_EQ(none.num_degenerate, 0);
  const SurfaceMap mirror = SurfaceMap::FromVertexMap(MirrorVertexMap(5, 4), grid.F());
  const OrientationCheck all = CheckOrientation(grid, grid, mirror);
  EXPECT_EQ(all.num_flipped, grid.num_faces());
}

TEST(Orientation, IdentityOnAThinShapeHasNoFlips) {
  // A sphere squashed to a thin disc: along the rim the vertex normals of neighbouring faces point
  // every which way, but each identity-mapped triangle lies in its own target face.
  const TriangleMesh sphere = MakeIcosphere(3);
  Vertices V = sphere.V();
  V.col(2) *= 0.01;
  const TriangleMesh disc(V, sphere.F());
  const SurfaceMap identity = SurfaceMap::FromVertexMap(
      Eigen::VectorXi::LinSpaced(disc.num_vertices(), 0, disc.num_vertices() - 1), disc.F());
  EXPECT_EQ(CheckOrientation(disc, disc, identity).num_flipped, 0);
  // Reversing the source's faces reverses every mapped triangle.
  Faces reversed = disc.F();
  reversed.col(1).swap(reversed.col(2));
  EXPECT_EQ(CheckOrientation(TriangleMesh(V, reversed), disc, identity).num_flipped,
            disc.num_faces());
}

TEST(Orientation, CollapsedTrianglesAreDegenerateNotFlipped) {
  const TriangleMesh grid = MakeGrid(2, 2);
  // Every source vertex to target vertex 0.
  const SurfaceMap collapse =
      SurfaceMap::FromVertexMap(Eigen::VectorXi::Zero(grid.num_vertices()), grid.F());
  const OrientationCheck check = CheckOrientation(grid, grid, collapse);
  EXPECT_EQ(check.num_flipped, 0);
  EXPECT_EQ(check.num_degenerate, grid.num_faces());
  EXPECT_EQ(check.num_flipped_large, 0);
  OrientationOptions every_flip_large;
  every_flip_large.large_fraction = 0.0;
  EXPECT_EQ(CheckOrientation(grid, grid, collapse, every_flip_large).num_flipped_large, 0);
}

TEST(Orientation, AMirrorKeepsAreasSoEveryFlipIsLarge) {
  const TriangleMesh grid = MakeGrid(5, 4);
  const SurfaceMap mirror = SurfaceMap::FromVertexMap(MirrorVertexMap(5, 4), grid.F());
  const OrientationCheck check = CheckOrientation(grid, grid, mirror);
  EXPECT_EQ(check.num_flipped_large, grid.num_faces());
  EXPECT_EQ(check.flipped_large, check.flipped);
}

// The unit square z = 0 as two faces (normal +z): face 0 below the diagonal y = x, face 1 above.
TriangleMesh UnitSquare() {
  Vertices V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  Faces F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  return TriangleMesh(V, F);
}

// The point (x, y) of UnitSquare() (exact for dyadic x, y).
SurfacePoint OnSquare(double x, double y) {
  SurfacePoint p;
  if (y <= x) {
    p.face = 0;
    p.bary = Eigen::Vector3d(1 - x, x - y, y);
  } else {
    p.face = 1;
    p.bary = Eigen::Vector3d(1 - y, x, y - x);
  }
  return p;
}

// Four separate right triangles of rest area 0.5 (legs `scale`·1 before scaling: area 0.5·scale²)
// mapped into the unit square: face 0 flipped with legs 1/2 (area 1/8), face 1 flipped with legs
// 1/16 (a sliver, area 1/512), face 2 unflipped with legs 1/2, face 3 collapsed to a point. At unit
// area (source 2·scale², target 1) the area ratios a_t/â_t are 1/2, 1/128, 1/2 and 0.
struct FoldAndSliver {
  TriangleMesh source, target;
  SurfaceMap P;
  explicit FoldAndSliver(double scale = 1.0, double fold_leg = 0.5) {
    Vertices V(12, 3);
    Faces F(4, 3);
    for (int t = 0; t < 4; ++t) {
      V.row(3 * t) << 2.0 * t, 0, 0;
      V.row(3 * t + 1) << 2.0 * t + 1, 0, 0;
      V.row(3 * t + 2) << 2.0 * t, 1, 0;
      F.row(t) << 3 * t, 3 * t + 1, 3 * t + 2;
    }
    source = TriangleMesh(scale * V, F);
    target = UnitSquare();
    const double s = 1.0 / 16;
    P = SurfaceMap({// fold: the legs swapped, so the image turns the other way
                    OnSquare(0, 0), OnSquare(0, fold_leg), OnSquare(fold_leg, 0),
                    // sliver, flipped the same way
                    OnSquare(0.5, 0.5), OnSquare(0.5, 0.5 + s), OnSquare(0.5 + s, 0.5),
                    // unflipped
                    OnSquare(0, 0), OnSquare(0.5, 0), OnSquare(0, 0.5),
                    // collapsed
                    OnSquare(0.25, 0.25), OnSquare(0.25, 0.25), OnSquare(0.25, 0.25)});
  }
};

TEST(Orientation, AFoldIsALargeFlipAndAFlippedSliverIsNot) {
  const FoldAndSliver pair;
  const OrientationCheck check = CheckOrientation(pair.source, pair.target, pair.P);
  EXPECT_EQ(check.num_flipped, 2);
  EXPECT_EQ(check.num_flipped_large, 1);
  EXPECT_EQ(check.num_degenerate, 1);
  EXPECT_EQ(check.flipped, Eigen::Vector4i(1, 1, 0, 0));
  EXPECT_EQ(check.flipped_large, Eigen::Vector4i(1, 0, 0, 0));
  EXPECT_EQ(check.degenerate, Eigen::Vector4i(0, 0, 0, 1));
  // The degenerate_ratio overload and default options agree.
  const OrientationCheck with_options =
      CheckOrientation(pair.source, pair.target, pair.P, OrientationOptions());
  EXPECT_EQ(with_options.flipped_large, check.flipped_large);
  EXPECT_EQ(with_options.num_flipped, check.num_flipped);
  // 0: every flipped triangle is large; a fraction above the fold's ratio (1/2): none.
  OrientationOptions options;
  options.large_fraction = 0.0;
  EXPECT_EQ(CheckOrientation(pair.source, pair.target, pair.P, options).num_flipped_large, 2);
  options.large_fraction = 0.75;
  EXPECT_EQ(CheckOrientation(pair.source, pair.target, pair.P, options).num_flipped_large, 0);
  // The collapsed triangle stays degenerate, however low the fraction.
  EXPECT_EQ(CheckOrientation(pair.source, pair.target, pair.P, options).num_degenerate, 1);
}

TEST(Orientation, TheLargeFlipThresholdIncludesItsBoundary) {
  // Fold legs 1/8: area 1/128, ratio (1/128) / (0.5 / 2) = 1/32 exactly.
  const FoldAndSliver pair(1.0, 0.125);
  OrientationOptions options;
  options.large_fraction = 1.0 / 32;
  EXPECT_EQ(CheckOrientation(pair.source, pair.target, pair.P, options).num_flipped_large, 1);
  options.large_fraction = std::nextafter(1.0 / 32, 1.0);
  EXPECT_EQ(CheckOrientation(pair.source, pair.target, pair.P, options).num_flipped_large, 0);
  options.large_fraction = std::nextafter(1.0 / 32, 0.0);
  EXPECT_EQ(CheckOrientation(pair.source, pair.target, pair.P, options).num_flipped_large, 1);
}

TEST(Orientation, LargeFlipsAreMeasuredAtUnitAreaOrInCommonUnits) {
  // Between the sliver's ratios at unit area (1/128 ≈ 0.0078) and in the target's units (1/256).
  OrientationOptions options;
  options.large_fraction = 0.005;
  for (const double scale : {1.0, 3.0, 0.25}) {  // the source's size does not matter at unit area
    const FoldAndSliver pair(scale);
    EXPECT_EQ(CheckOrientation(pair.source, pair.target, pair.P, options).num_flipped_large, 2)
        << scale;
  }
  options.common_scale = true;  // source area 2, target 1: the sliver's ratio halves
  const FoldAndSliver pair;
  EXPECT_EQ(CheckOrientation(pair.source, pair.target, pair.P, options).num_flipped_large, 1);
}

TEST(Orientation, ABadLargeFlipFractionIsAnInputError) {
  const FoldAndSliver pair;
  for (const double bad :
       {-0.01, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    OrientationOptions options;
    options.large_fraction = bad;
    EXPECT_THROW(CheckOrientation(pair.source, pair.target, pair.P, options), InputError) << bad;
  }
}

}  // namespace
}  // namespace libmatch
