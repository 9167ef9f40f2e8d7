#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "libmatch/eval/curvature.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"
#include "libmatch/visual/image.h"
#include "libmatch/visual/normal_transfer.h"
#include "libmatch/visual/panel.h"
#include "libmatch/visual/planar_uv.h"
#include "libmatch/visual/texture.h"
#include "libmatch/visual/texture_transfer.h"
#include "test_support.h"

namespace libmatch {
namespace {

SurfaceMap Identity(const TriangleMesh& m) {
  return SurfaceMap::FromVertexMap(
      Eigen::VectorXi::LinSpaced(m.num_vertices(), 0, m.num_vertices() - 1), m.F());
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int CountLinesStartingWith(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.rfind(prefix, 0) == 0;
  return n;
}

TEST(PlanarUV, GridProjectsToItsOwnCoordinates) {
  const TriangleMesh grid = MakeGrid(4, 2, 2.0, 1.0);
  for (const int axis : {2, -1}) {
    const Eigen::MatrixX2d uv = PlanarProjectionUV(grid.V(), {axis, 1.0});
    for (int v = 0; v < grid.num_vertices(); ++v) {
      EXPECT_NEAR(uv(v, 0), grid.V()(v, 0) / 2.0, 1e-12) << "axis " << axis;
      EXPECT_NEAR(uv(v, 1), grid.V()(v, 1) / 2.0, 1e-12) << "axis " << axis;
    }
  }
  EXPECT_THROW(PlanarProjectionUV(grid.V(), {3, 1.0}), InputError);
}

TEST(TextureTransfer, IdentityReproducesTheTargetUVsExactly) {
  const TriangleMesh sphere = MakeIcosphere(2);
  const Eigen::MatrixX2d uv = PlanarProjectionUV(sphere.V());
  const Eigen::MatrixX2d transferred = TransferUV(Identity(sphere), uv, sphere.F());
  EXPECT_EQ(transferred, uv);
}

TEST(TextureTransfer, WritesObjMtlAndPngThatReferToEachOther) {
  const TriangleMesh grid = MakeGrid(3, 3);
  const std::string dir = testing::MakeTempDir("textured_obj");
  const Image texture = MakeCheckerTexture(64, 4);
  WriteTexturedObj(dir + "/mapped.obj", grid.V(), grid.F(), PlanarProjectionUV(grid.V()), texture);
  const std::string obj = ReadText(dir + "/mapped.obj");
  EXPECT_EQ(CountLinesStartingWith(obj, "v "), grid.num_vertices());
  EXPECT_EQ(CountLinesStartingWith(obj, "vt "), grid.num_vertices());
  EXPECT_EQ(CountLinesStartingWith(obj, "f "), grid.num_faces());
  EXPECT_NE(obj.find("mtllib mapped.mtl"), std::string::npos);
  EXPECT_NE(ReadText(dir + "/mapped.mtl").find("map_Kd mapped_texture.png"), std::string::npos);
  const Image png = ReadPng(dir + "/mapped_texture.png");
  EXPECT_EQ(png.width, 64);
  EXPECT_EQ(png.rgb, texture.rgb);
  EXPECT_THROW(
      WriteTexturedObj(dir + "/bad.obj", grid.V(), grid.F(), Eigen::MatrixX2d::Zero(2, 2), texture),
      InputError);
}

TEST(NormalTransfer, ColoursOfASphereAndThePlyFile) {
  const TriangleMesh sphere = MakeIcosphere(1);
  const Eigen::MatrixX3d colors = TransferNormalColors(Identity(sphere), sphere);
  // On a sphere about the origin the unit normal is the unit position.
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    const Eigen::RowVector3d expected = (sphere.V().row(v).normalized().array() + 1.0) * 0.5;
    EXPECT_LT((colors.row(v) - expected).norm(), 0.05);
  }
  const std::string path = testing::MakeTempDir("colored_ply") + "/normals.ply";
  WriteColoredPly(path, sphere.V(), sphere.F(), colors);
  const std::string ply = ReadText(path);
  EXPECT_NE(ply.find("element vertex " + std::to_string(sphere.num_vertices())), std::string::npos);
  EXPECT_NE(ply.find("property uchar red"), std::string::npos);
  EXPECT_EQ(CountLinesStartingWith(ply, "3 "), sphere.num_faces());
}

TEST(Png, RoundTripsPixels) {
  Image im(5, 3, 10, 20, 30);
  im.at(4, 2)[1] = 200;
  const std::string path = testing::MakeTempDir("png") + "/tiny.png";
  WritePng(path, im);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 5);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.rgb, im.rgb);
  EXPECT_THROW(WritePng(path, Image()), InputError);
}

TEST(Panel, IdentityResultPaneEqualsTheTargetPane) {
  const TriangleMesh sphere = MakeIcosphere(2);
  PanelOptions options;
  options.view.width = 96;
  options.view.height = 80;
  options.texture_size = 128;
  options.texture_cells = 8;
  const SurfaceMap identity = Identity(sphere);
  for (const PanelStyle style : {PanelStyle::kTexture, PanelStyle::kNormals}) {
    options.style = style;
    const Image panel = RenderMapPanel(sphere, sphere, &identity, identity, options);
    ASSERT_EQ(panel.width, 3 * 96 + 2 * 8);
    ASSERT_EQ(panel.height, 80);
    int differing = 0;
    for (int y = 0; y < 80; ++y)
      for (int x = 0; x < 96; ++x)
        for (int c = 0; c < 3; ++c)
          differing += panel.at(x, y)[c] != panel.at(x + 2 * (96 + 8), y)[c];
    EXPECT_EQ(differing, 0);
    EXPECT_FALSE(panel.at(48, 40)[0] == 255 && panel.at(48, 40)[1] == 255 &&
                 panel.at(48, 40)[2] == 255);
  }
  const Image two = RenderMapPanel(sphere, sphere, nullptr, identity, options);
  EXPECT_EQ(two.width, 2 * 96 + 8);
  const std::string path = testing::MakeTempDir("panel") + "/panel.png";
  WritePanel(path, sphere, sphere, &identity, identity, options);
  EXPECT_EQ(ReadPng(path).width, 3 * 96 + 2 * 8);
}

}  // namespace
}  // namespace libmatch
