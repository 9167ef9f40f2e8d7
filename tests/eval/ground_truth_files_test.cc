#include "libmatch/eval/ground_truth_files.h"

#include <gtest/gtest.h>

#include <fstream>

#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

std::string Write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

int VertexOf(const SurfacePoint& p, const Faces& F) { return VertexOfSurfacePoint(p, F); }

TEST(LoadGroundTruth, FaustVtsIsOneBasedLineByLineAndFindsTheSymmetricFile) {
  const TriangleMesh grid = MakeGrid(3, 3);  // 16 vertices
  const std::string dir = testing::MakeTempDir("gt_vts");
  GroundTruthFiles files;
  files.type = "vts";
  files.source = Write(dir + "/A.vts", "1\n5\n16\n");
  files.target = Write(dir + "/B.vts", "2\n6\n1\n");
  Write(dir + "/B.sym.vts", "16\n15\n14\n");
  const GroundTruth gt = *LoadGroundTruth(files, grid, grid);
  ASSERT_EQ(gt.size(), 3);
  EXPECT_EQ(gt.source_vertices(0), 0);
  EXPECT_EQ(gt.source_vertices(2), 15);
  EXPECT_EQ(VertexOf(gt.target_points[0], grid.F()), 1);
  EXPECT_EQ(VertexOf(gt.target_points[2], grid.F()), 0);
  ASSERT_TRUE(gt.has_symmetric());
  EXPECT_EQ(VertexOf(gt.symmetric_target_points[1], grid.F()), 14);
  files.find_symmetric = false;
  EXPECT_FALSE(LoadGroundTruth(files, grid, grid)->has_symmetric());
  files.target = Write(dir + "/C.vts", "2\n6\n");
  EXPECT_THROW(LoadGroundTruth(files, grid, grid), InputError);
  files.target = Write(dir + "/D.vts", "2\n6\n17\n");  // 17 > 16 vertices
  EXPECT_THROW(LoadGroundTruth(files, grid, grid), InputError);
}

TEST(LoadGroundTruth, ShrecLandmarksAreZeroBasedAndSkipTheFirstLines) {
  const TriangleMesh grid = MakeGrid(3, 3);
  const std::string dir = testing::MakeTempDir("gt_landmarks");
  GroundTruthFiles files;
  files.type = "landmarks";
  files.source = Write(dir + "/a.vts", "0 0 0 0\n5 0 0 0\n9 0 0 0\n");
  files.target = Write(dir + "/b.vts", "3 0 0 0\n7 0 0 0\n15 0 0 0\n");
  files.skip_landmarks = 1;
  const GroundTruth gt = *LoadGroundTruth(files, grid, grid);
  ASSERT_EQ(gt.size(), 2);
  EXPECT_EQ(gt.source_vertices(0), 5);
  EXPECT_EQ(VertexOf(gt.target_points[1], grid.F()), 15);
  files.skip_landmarks = 3;
  EXPECT_THROW(LoadGroundTruth(files, grid, grid), InputError);
}

TEST(LoadGroundTruth, VertexMapNoneAndUnknownTypes) {
  const TriangleMesh grid = MakeGrid(1, 1);  // 4 vertices
  const std::string dir = testing::MakeTempDir("gt_v2v");
  GroundTruthFiles files;
  EXPECT_FALSE(LoadGroundTruth(files, grid, grid).has_value());
  files.type = "v2v";
  files.source = Write(dir + "/v2v.txt", "3\n2\n1\n0\n");
  const GroundTruth gt = *LoadGroundTruth(files, grid, grid);
  ASSERT_EQ(gt.size(), 4);
  EXPECT_EQ(VertexOf(gt.target_points[0], grid.F()), 3);
  files.type = "dense";
  EXPECT_THROW(LoadGroundTruth(files, grid, grid), InputError);
}

}  // namespace
}  // namespace libmatch
