// The `evaluate` program end to end on generated meshes: outputs, exit codes, messages.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_io.h"
#include "test_support.h"

namespace libmatch {
namespace {

testing::ProgramResult RunEvaluate(const std::string& args) {
  return testing::RunProgram("evaluate", args);
}

TEST(EvaluateApp, IdentityMapWithVertexGroundTruthAndPictures) {
  const std::string dir = testing::MakeTempDir("evaluate_app");
  const TriangleMesh sphere = MakeIcosphere(2);
  WriteMesh(dir + "/sphere.off", sphere.V(), sphere.F());
  std::ofstream map(dir + "/identity.txt");
  for (int v = 0; v < sphere.num_vertices(); ++v) map << v << "\n";
  map.close();
  const testing::ProgramResult r = RunEvaluate(
      "--source " + dir + "/sphere.off --target " + dir + "/sphere.off --map " + dir +
      "/identity.txt --gt-v2v " + dir + "/identity.txt --reverse-map " + dir +
      "/identity.txt --geodesic exact --threads 1 --regions 5 --pictures --output " + dir + "/out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("geodesic error (exact, 162 pairs): mean 0.0000"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("worst region (of 5 measured): mean 0.0000 = 1.00 x median"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("flipped triangles:    0 of 320  (0 large: mapped area >= 1 % of rest; 0 "
                          "degenerate)"),
            std::string::npos)
      << r.output;
  for (const char* file :
       {"summary.json", "geodesic_error_curve.csv", "region_errors.csv", "texture.obj",
        "texture.mtl", "texture_texture.png", "normals.ply", "panel.png"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + file)) << file;
}

TEST(EvaluateApp, BadInputExitsTwoWithAMessage) {
  const std::string dir = testing::MakeTempDir("evaluate_app_bad");
  const TriangleMesh grid = MakeGrid(2, 2);
  WriteMesh(dir + "/grid.obj", grid.V(), grid.F());
  std::ofstream(dir + "/short.txt") << "0\n1\n";
  testing::ProgramResult r =
      RunEvaluate("--source " + dir + "/grid.obj --target " + dir + "/grid.obj --map " + dir +
                  "/short.txt --output " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("short.txt"), std::string::npos) << r.output;
  r = RunEvaluate("--source " + dir + "/grid.obj --output " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("required"), std::string::npos) << r.output;
  r = RunEvaluate("--source " + dir + "/grid.obj --target " + dir + "/grid.obj --map " + dir +
                  "/short.txt --large-flip-fraction -0.5 --output " + dir + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--large-flip-fraction"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
  r = RunEvaluate("--bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown option --bogus"), std::string::npos) << r.output;
  EXPECT_EQ(RunEvaluate("--help").exit_code, 0);
}

}  // namespace
}  // namespace libmatch
