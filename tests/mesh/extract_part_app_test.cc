// The extract-part program: a part and its index file, and clean refusals of bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "test_support.h"

namespace libmatch {
namespace {

TEST(ExtractPartApp, WritesAValidPartAndItsIndex) {
  const std::string dir = testing::MakeTempDir("extract_part");
  const TriangleMesh sphere = MakeIcosphere(3, 1.0);
  WriteMesh(dir + "/sphere.off", sphere.V(), sphere.F());
  const testing::ProgramResult r = testing::RunProgram(
      "extract-part", "--mesh " + dir + "/sphere.off --center 7 --radius 0.8 --output " + dir +
                          "/cap.obj --index-output " + dir + "/cap_to_sphere.txt");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 boundary loop"), std::string::npos) << r.output;
  const TriangleMesh cap = LoadMesh(dir + "/cap.obj").mesh;
  const Eigen::VectorXi index =
      ReadVertexMap(dir + "/cap_to_sphere.txt", cap.num_vertices(), sphere.num_vertices());
  for (int i = 0; i < cap.num_vertices(); ++i)
    EXPECT_LT((cap.V().row(i) - sphere.V().row(index[i])).norm(), 1e-12);
  EXPECT_LT(cap.num_vertices(), sphere.num_vertices() / 2);
}

TEST(ExtractPartApp, BadInputNamesTheProblemAndWritesNothing) {
  const std::string dir = testing::MakeTempDir("extract_part_bad");
  const TriangleMesh sphere = MakeIcosphere(1, 1.0);
  WriteMesh(dir + "/sphere.off", sphere.V(), sphere.F());
  const testing::ProgramResult far = testing::RunProgram(
      "extract-part",
      "--mesh " + dir + "/sphere.off --center 999 --radius 0.5 --output " + dir + "/p.obj");
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_NE(far.output.find("sphere.off: --center 999 is not a vertex"), std::string::npos)
      << far.output;
  const testing::ProgramResult rotate = testing::RunProgram(
      "extract-part", "--mesh " + dir +
                          "/sphere.off --center 0 --radius 0.5 --rotate w:3 --output " + dir +
                          "/p.obj");
  EXPECT_EQ(rotate.exit_code, 2);
  EXPECT_NE(rotate.output.find("--rotate expects AXIS:DEG"), std::string::npos) << rotate.output;
  const testing::ProgramResult small = testing::RunProgram(
      "extract-part",
      "--mesh " + dir + "/sphere.off --center 0 --radius 0.01 --output " + dir + "/p.obj");
  EXPECT_EQ(small.exit_code, 2);
  EXPECT_NE(small.output.find("use a larger --radius"), std::string::npos) << small.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/p.obj"));
}

}  // namespace
}  // namespace libmatch
