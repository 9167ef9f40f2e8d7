// The `transfer-mesh` program: one target and a collection, face count and polygon sizes kept,
// vertices on each target; bad input writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/projection/projector.h"
#include "test_support.h"

namespace libmatch {
namespace {

TEST(TransferMeshApp, CarriesAQuadMeshToEveryTargetOfACollection) {
  const std::string dir = testing::MakeTempDir("transfer_mesh_app");
  const TriangleMesh source = MakeTorus(24, 12);
  WriteMesh(dir + "/source.off", source.V(), source.F());
  // M: a coarse mixed quad/triangle mesh of the torus, written as OBJ.
  PolygonMeshData mesh;
  mesh.V = MakeTorus(8, 4).V();
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 4; ++j) {
      const int a = i * 4 + j, b = ((i + 1) % 8) * 4 + j, c = ((i + 1) % 8) * 4 + (j + 1) % 4,
                d = i * 4 + (j + 1) % 4;
      if (j == 0) {
        mesh.faces.push_back({a, b, c});
        mesh.faces.push_back({a, c, d});
      } else {
        mesh.faces.push_back({a, b, c, d});
      }
    }
  WritePolygonMesh(dir + "/quads.obj", mesh.V, mesh.faces);

  std::string collection;
  std::vector<TriangleMesh> targets;
  for (int t = 0; t < 2; ++t) {
    targets.push_back(MakeTorus(20 + 7 * t, 9 + 4 * t, 1.0 + 0.2 * t, 0.3 + 0.1 * t));
    const std::string name = dir + "/target" + std::to_string(t);
    WriteMesh(name + ".off", targets[t].V(), targets[t].F());
    WriteSurfaceMap(name + "_map.txt", ProjectOnce(source.V(), targets[t].V(), targets[t].F(), 1),
                    targets[t].num_vertices(), targets[t].num_faces());
    collection += " --target " + name + ".off --map " + name + "_map.txt";
  }
  const std::string common = "--source " + dir + "/source.off --mesh " + dir + "/quads.obj";
  const testing::ProgramResult one = testing::RunProgram(
      "transfer-mesh", common + " --target " + dir + "/target0.off --map " + dir +
                           "/target0_map.txt --output " + dir + "/one.off");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const testing::ProgramResult many = testing::RunProgram(
      "transfer-mesh", common + collection + " --output-dir " + dir + "/remeshed");
  ASSERT_EQ(many.exit_code, 0) << many.output;

  const std::vector<std::string> outputs = {dir + "/one.off", dir + "/remeshed/target0.obj",
                                            dir + "/remeshed/target1.obj"};
  for (size_t k = 0; k < outputs.size(); ++k) {
    const TriangleMesh& target = targets[k == 2 ? 1 : 0];
    const PolygonMeshData out = ReadPolygonMesh(outputs[k]);
    EXPECT_EQ(out.faces, mesh.faces) << outputs[k];  // same count, sizes and corners
    ASSERT_EQ(out.V.rows(), mesh.V.rows());
    const SurfaceMap closest = ProjectOnce(out.V, target.V(), target.F(), 1);
    for (int i = 0; i < out.V.rows(); ++i)
      EXPECT_LT((closest[i].Evaluate(target.V(), target.F()) - out.V.row(i)).norm(), 1e-9)
          << outputs[k] << " " << i;
  }
  // The single-target output and the collection's first agree (to the file's 17 digits).
  EXPECT_LT((ReadPolygonMesh(outputs[0]).V - ReadPolygonMesh(outputs[1]).V).cwiseAbs().maxCoeff(),
            1e-15);

  // A map that does not fit its target: exit 2, nothing written.
  const testing::ProgramResult bad = testing::RunProgram(
      "transfer-mesh", common + " --target " + dir + "/target1.off --map " + dir +
                           "/target0_map.txt --output-dir " + dir + "/bad");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("target0_map.txt"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad"));
}

}  // namespace
}  // namespace libmatch
