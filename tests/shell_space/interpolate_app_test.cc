// The `interpolate` program: frames, filmstrip and energies in the output directory; bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "libmatch/mesh/mesh_io.h"
#include "libmatch/visual/image.h"
#include "shell_test_meshes.h"
#include "test_support.h"

namespace libmatch {
namespace {

TEST(InterpolateApp, WritesFramesFilmstripAndEnergies) {
  const std::string dir = testing::MakeTempDir("interpolate_app");
  const TriangleMesh strip = testing::MakeSymmetricStrip(4, 2, 0.5);
  WriteMesh(dir + "/a.obj", strip.V(), strip.F());
  WriteMesh(dir + "/b.obj", testing::BendAroundY(strip.V(), 1.5), strip.F());
  const testing::ProgramResult r = testing::RunProgram(
      "interpolate", "--source " + dir + "/a.obj --deformed " + dir +
                         "/b.obj --frames 3 --pane-size 64 --threads 1 --output " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int k = 0; k <= 4; ++k) {
    const std::string frame = dir + "/out/frame_00" + std::to_string(k) + ".obj";
    ASSERT_TRUE(std::filesystem::exists(frame)) << frame;
    EXPECT_EQ(ReadMesh(frame).F, strip.F());
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/frame_005.obj"));
  EXPECT_EQ(ReadMesh(dir + "/out/frame_000.obj").V, strip.V());
  const Image film = ReadPng(dir + "/out/filmstrip.png");
  EXPECT_EQ(film.width, 5 * 64 + 4 * 8);
  std::ifstream json(dir + "/out/energies.json");
  std::stringstream text;
  text << json.rdbuf();
  EXPECT_NE(text.str().find("\"path_energy\""), std::string::npos);
  EXPECT_NE(text.str().find("\"linear_blend_energy\""), std::string::npos);
  EXPECT_NE(r.output.find("ratio"), std::string::npos) << r.output;

  // Different connectivity: exit 2 naming the file, no output directory.
  WriteMesh(dir + "/other.obj", testing::MakeSymmetricStrip(3, 2, 0.5).V(),
            testing::MakeSymmetricStrip(3, 2, 0.5).F());
  const testing::ProgramResult bad =
      testing::RunProgram("interpolate", "--source " + dir + "/a.obj --deformed " + dir +
                                             "/other.obj --output " + dir + "/bad");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("other.obj"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad"));

  // Numbers are whole tokens in range, named in the error: no "2x" read as 2, no NaN weight.
  for (const std::string& option :
       {"--frames 2x", "--frames 0", "--eta nan", "--alpha -1", "--threads -2", "--pane-size 8"}) {
    const testing::ProgramResult r =
        testing::RunProgram("interpolate", "--source " + dir + "/a.obj --deformed " + dir +
                                               "/b.obj --output " + dir + "/bad " + option);
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.output;
    EXPECT_NE(r.output.find(option.substr(0, option.find(' '))), std::string::npos)
        << option << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir + "/bad")) << option;
  }
}

}  // namespace
}  // namespace libmatch
