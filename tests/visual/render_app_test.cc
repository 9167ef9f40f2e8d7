// The `render` program: a mesh picture and a map panel of the requested size, and its errors.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/visual/image.h"
#include "test_support.h"

namespace libmatch {
namespace {

int RunRender(const std::string& args, std::string* output) {
  const testing::ProgramResult r = testing::RunProgram("render", args);
  *output += r.output;
  return r.exit_code;
}

TEST(RenderApp, MeshPictureAndMapPanel) {
  const std::string dir = testing::MakeTempDir("render_app");
  const TriangleMesh sphere = MakeIcosphere(2);
  WriteMesh(dir + "/sphere.ply", sphere.V(), sphere.F());
  std::ofstream map(dir + "/identity.txt");
  for (int v = 0; v < sphere.num_vertices(); ++v) map << v << "\n";
  map.close();
  std::string out;
  ASSERT_EQ(
      RunRender("--mesh " + dir + "/sphere.ply --color normals --width 64 --height 48 --output " +
                    dir + "/mesh.png",
                &out),
      0)
      << out;
  const Image mesh = ReadPng(dir + "/mesh.png");
  EXPECT_EQ(mesh.width, 64);
  EXPECT_EQ(mesh.height, 48);
  ASSERT_EQ(RunRender("--source " + dir + "/sphere.ply --target " + dir + "/sphere.ply --map " +
                          dir + "/identity.txt --initial-map " + dir +
                          "/identity.txt --width 64 --height 48 --output " + dir + "/panel.png",
                      &out),
            0)
      << out;
  EXPECT_EQ(ReadPng(dir + "/panel.png").width, 3 * 64 + 2 * 8);
  out.clear();
  EXPECT_EQ(
      RunRender("--mesh " + dir + "/sphere.ply --color purple --output " + dir + "/x.png", &out),
      2);
  EXPECT_NE(out.find("--color"), std::string::npos) << out;
}

}  // namespace
}  // namespace libmatch
