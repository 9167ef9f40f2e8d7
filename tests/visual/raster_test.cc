#include "libmatch/visual/raster.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"
#include "libmatch/visual/planar_uv.h"
#include "libmatch/visual/texture.h"

namespace libmatch {
namespace {

bool IsBackground(const Image& im, int x, int y) {
  const std::uint8_t* p = im.at(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

TEST(RenderMesh, SphereCoversTheCentreAndLeavesTheCornersEmpty) {
  RenderView view;
  view.width = 160;
  view.height = 120;
  view.azimuth_deg = 30;
  view.elevation_deg = 20;
  const TriangleMesh sphere = MakeIcosphere(3, 2.0);
  const Image im = RenderMesh(sphere.V(), sphere.F(), {}, view);
  ASSERT_EQ(im.width, 160);
  ASSERT_EQ(im.height, 120);
  EXPECT_FALSE(IsBackground(im, 80, 60));
  for (const auto& [x, y] : {std::pair{0, 0}, {159, 0}, {0, 119}, {159, 119}})
    EXPECT_TRUE(IsBackground(im, x, y));
  // Framing fits the projected bounding box (height ≈ 2r) into (1 − 2·margin)·120 px, so the
  // sphere's silhouette is a disc of radius ≈ 0.9·60 px around the centre.
  const double r = 0.9 * 60.0;
  EXPECT_FALSE(IsBackground(im, 80 + static_cast<int>(0.9 * r), 60));
  EXPECT_TRUE(IsBackground(im, 80 + static_cast<int>(1.1 * r), 60));
  std::set<int> shades;
  for (int x = 0; x < im.width; ++x) shades.insert(im.at(x, 60)[0]);
  EXPECT_GT(shades.size(), 10u) << "shading should vary across the sphere";
}

TEST(RenderMesh, NearerSurfaceHidesTheFartherOne) {
  // A red unit square at z = 0 and a smaller blue one in front of it at z = 1.
  Vertices V(8, 3);
  V << -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0,  //
      -0.3, -0.3, 1, 0.3, -0.3, 1, 0.3, 0.3, 1, -0.3, 0.3, 1;
  Faces F(4, 3);
  F << 0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7;
  SurfaceColors colors;
  colors.vertex_colors.resize(8, 3);
  for (int i = 0; i < 8; ++i)
    colors.vertex_colors.row(i) = i < 4 ? Eigen::RowVector3d(1, 0, 0) : Eigen::RowVector3d(0, 0, 1);
  RenderView front;
  front.width = front.height = 64;
  const Image seen_from_front = RenderMesh(V, F, colors, front);
  const std::uint8_t* centre = seen_from_front.at(32, 32);
  EXPECT_GT(centre[2], 100);
  EXPECT_LT(centre[0], 30);
  RenderView back = front;
  back.azimuth_deg = 180;
  const Image seen_from_back = RenderMesh(V, F, colors, back);
  EXPECT_GT(seen_from_back.at(32, 32)[0], 100);
  EXPECT_LT(seen_from_back.at(32, 32)[2], 30);
}

TEST(RenderMesh, TextureIsSampledAtTheUVs) {
  const TriangleMesh grid = MakeGrid(4, 4);
  const Image texture = MakeCheckerTexture(256, 8);
  SurfaceColors colors;
  colors.texture = &texture;
  colors.uv = PlanarProjectionUV(grid.V(), {2, 1.0});
  RenderView view;
  view.width = view.height = 128;
  view.supersample = 1;
  const Image im = RenderMesh(grid.V(), grid.F(), colors, view);
  std::set<std::array<int, 3>> distinct;
  for (int y = 40; y < 88; ++y)
    for (int x = 40; x < 88; ++x) distinct.insert({im.at(x, y)[0], im.at(x, y)[1], im.at(x, y)[2]});
  EXPECT_GT(distinct.size(), 20u);
}

TEST(RenderMesh, MismatchedColoursAreRefused) {
  const TriangleMesh grid = MakeGrid(2, 2);
  SurfaceColors colors;
  colors.vertex_colors = Eigen::MatrixX3d::Zero(3, 3);
  EXPECT_THROW(RenderMesh(grid.V(), grid.F(), colors), InputError);
  RenderView bad;
  bad.width = 0;
  EXPECT_THROW(RenderMesh(grid.V(), grid.F(), {}, bad), InputError);
}

}  // namespace
}  // namespace libmatch
