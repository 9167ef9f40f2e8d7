#include "libmatch/visual/view.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/visual/filmstrip.h"
#include "libmatch/visual/texture.h"

namespace libmatch {
namespace {

// A box-like ellipsoid with semi-axes (a, b, c) along x, y, z.
TriangleMesh Ellipsoid(double a, double b, double c) {
  const TriangleMesh sphere = MakeIcosphere(3);
  Vertices V = sphere.V();
  V.col(0) *= a;
  V.col(1) *= b;
  V.col(2) *= c;
  return sphere.WithVertices(V);
}

TEST(SilhouetteArea, OfAnEllipsoidAlongItsAxes) {
  const TriangleMesh e = Ellipsoid(3.0, 1.0, 0.5);
  // Projected ellipses: π·b·c along x, π·a·c along y, π·a·b along z (within the grid's error).
  EXPECT_NEAR(SilhouetteArea(e.V(), e.F(), Eigen::Vector3d::UnitX()), M_PI * 0.5,
              0.05 * M_PI * 0.5);
  EXPECT_NEAR(SilhouetteArea(e.V(), e.F(), Eigen::Vector3d::UnitY()), M_PI * 1.5,
              0.05 * M_PI * 1.5);
  EXPECT_NEAR(SilhouetteArea(e.V(), e.F(), Eigen::Vector3d::UnitZ()), M_PI * 3.0,
              0.05 * M_PI * 3.0);
}

// A standing figure, z up, thin along y (TOSCA's convention): seen from the front (along y), z up
// on screen — not from above, as the fixed default camera (looking down −z) would.
TEST(AutomaticView, LooksAtTheLargestSilhouetteWithTheVerticalUp) {
  const TriangleMesh standing = Ellipsoid(1.0, 0.2, 2.0);
  const RenderView view = AutomaticView({&standing});
  EXPECT_NEAR(std::abs(view.direction.normalized().y()), 1.0, 1e-6);
  EXPECT_GT(view.direction.y(), 0.0);  // the positive side, deterministically
  Eigen::Vector3d eye, right, up;
  ViewFrame(view, &eye, &right, &up);
  EXPECT_NEAR(up.z(), 1.0, 1e-6);

  // FAUST's convention (y up, thin along z): from +z with y up, as before.
  const TriangleMesh faust_like = Ellipsoid(0.5, 1.0, 0.2);
  ViewFrame(AutomaticView({&faust_like}), &eye, &right, &up);
  EXPECT_NEAR(eye.z(), 1.0, 1e-6);
  EXPECT_NEAR(up.y(), 1.0, 1e-6);
}

// The bundled deformed spot (y up, thin along x): drawn from the side along its thinnest axis, y
// up, although the view along its second axis (from above) shows a slightly larger silhouette.
TEST(AutomaticView, DrawsTheDeformedSpotFromTheSide) {
  const TriangleMesh spot =
      LoadMesh(std::string(LIBMATCH_SOURCE_DIR) + "/data/example/spot_deformed.obj").mesh;
  Eigen::Vector3d eye, right, up;
  ViewFrame(AutomaticView({&spot}), &eye, &right, &up);
  EXPECT_GT(std::abs(eye.x()), 0.99);
  EXPECT_GT(up.y(), 0.99);
}

TEST(AutomaticView, FollowsTheShapeAndIsOneViewForSeveral) {
  const TriangleMesh a = Ellipsoid(1.0, 0.2, 2.0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const TriangleMesh rotated = a.WithVertices(a.V() * R.transpose());
  const Eigen::Vector3d d = AutomaticView({&rotated}).direction.normalized();
  EXPECT_NEAR(std::abs(d.dot(R * Eigen::Vector3d::UnitY())), 1.0, 1e-6);
  // Together with a translated, scaled copy: still the common thin axis.
  const TriangleMesh moved = a.WithVertices((3.0 * a.V()).rowwise() + Eigen::RowVector3d(5, -2, 1));
  EXPECT_NEAR(std::abs(AutomaticView({&a, &moved}).direction.normalized().y()), 1.0, 1e-6);
}

TEST(Filmstrip, OnePanePerFrameOnACommonFraming) {
  const TriangleMesh sphere = MakeIcosphere(2);
  std::vector<Vertices> frames;
  for (int k = 0; k < 3; ++k)
    frames.push_back((sphere.V().rowwise() + Eigen::RowVector3d(2.0 * k, 0, 0)).eval());
  FilmstripOptions options;
  options.view.width = options.view.height = 60;
  const Image strip = RenderFilmstrip(frames, sphere.F(), options);
  EXPECT_EQ(strip.width, 3 * 60 + 2 * 8);
  // The moving sphere sits left in the first pane and right in the last (one framing for all).
  auto column_has_surface = [&](int x) {
    for (int y = 0; y < strip.height; ++y)
      if (strip.at(x, y)[0] != 255 || strip.at(x, y)[1] != 255) return true;
    return false;
  };
  EXPECT_TRUE(column_has_surface(10));
  EXPECT_FALSE(column_has_surface(50));
  EXPECT_FALSE(column_has_surface(2 * 68 + 10));
  EXPECT_TRUE(column_has_surface(2 * 68 + 50));
}

TEST(DefaultCheckerCells, FinerForFinerMeshes) {
  EXPECT_EQ(DefaultCheckerCells(500), 24);
  EXPECT_GT(DefaultCheckerCells(10000), DefaultCheckerCells(3000));
  EXPECT_EQ(DefaultCheckerCells(1000000), 64);
}

}  // namespace
}  // namespace libmatch
