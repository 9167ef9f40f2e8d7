#include "libmatch/mesh/map_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

std::string WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

TEST(MapIo, SurfaceMapRoundTripIsExact) {
  const std::string dir = testing::MakeTempDir("map_round_trip");
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<SurfacePoint> points(57);
  for (auto& p : points) {
    p.face = static_cast<int>(rng() % 80);
    p.bary << u(rng), u(rng), u(rng);
    p.bary /= p.bary.sum();
  }
  const SurfaceMap map(points);
  WriteSurfaceMap(dir + "/m.txt", map, 42, 80);
  const SurfaceMap back = ReadSurfaceMap(dir + "/m.txt", 57, 42, 80);
  ASSERT_EQ(back.size(), 57);
  for (int i = 0; i < 57; ++i) {
    EXPECT_EQ(back[i].face, map[i].face);
    EXPECT_EQ(back[i].bary, map[i].bary);  // %.17g round-trips doubles exactly
  }
  std::ifstream in(dir + "/m.txt");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, "# libmatch surface map");
}

TEST(MapIo, MapWithNaNOrBadFaceIsNeverWritten) {
  const std::string dir = testing::MakeTempDir("map_nan");
  std::vector<SurfacePoint> rows(3);
  for (int i = 0; i < 3; ++i) rows[i].face = i;
  std::vector<SurfacePoint> nan_rows = rows;
  nan_rows[1].bary(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(WriteSurfaceMap(dir + "/nan.txt", SurfaceMap(nan_rows), 10, 16), SolveError);
  std::vector<SurfacePoint> face_rows = rows;
  face_rows[2].face = 16;
  EXPECT_THROW(WriteSurfaceMap(dir + "/face.txt", SurfaceMap(face_rows), 10, 16), SolveError);
  EXPECT_FALSE(std::filesystem::exists(dir + "/nan.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/face.txt"));
  EXPECT_NO_THROW(WriteSurfaceMap(dir + "/ok.txt", SurfaceMap(rows), 10, 16));
}

TEST(MapIo, SurfaceMapWithWrongCountsIsRefused) {
  const std::string dir = testing::MakeTempDir("map_counts");
  std::vector<SurfacePoint> rows(3);
  for (int i = 0; i < 3; ++i) rows[i].face = 5 * i;
  WriteSurfaceMap(dir + "/m.txt", SurfaceMap(rows), 10, 16);
  EXPECT_THROW(ReadSurfaceMap(dir + "/m.txt", 4, 10, 16), InputError);
  EXPECT_THROW(ReadSurfaceMap(dir + "/m.txt", 3, 11, 16), InputError);
  EXPECT_THROW(ReadSurfaceMap(dir + "/m.txt", 3, 10, 17), InputError);
  EXPECT_NO_THROW(ReadSurfaceMap(dir + "/m.txt", 3, 10, 16));
  WriteText(dir + "/bad.txt", "source_vertices 1 target_vertices 3 target_faces 1\n0 0.5 0.6 0\n");
  try {
    ReadSurfaceMap(dir + "/bad.txt", 1, 3, 1);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.txt:2"), std::string::npos) << e.what();
  }
  WriteText(dir + "/short.txt", "source_vertices 2 target_vertices 3 target_faces 1\n0 1 0 0\n");
  EXPECT_THROW(ReadSurfaceMap(dir + "/short.txt", 2, 3, 1), InputError);
}

TEST(MapIo, VertexMapsZeroAndOneBased) {
  const std::string dir = testing::MakeTempDir("v2v");
  WriteText(dir + "/zero.txt", "0\n4\n2\n");
  EXPECT_EQ(ReadVertexMap(dir + "/zero.txt", 3, 5), Eigen::Vector3i(0, 4, 2));
  EXPECT_EQ(ReadVertexMap(dir + "/zero.txt", 3, 6, false), Eigen::Vector3i(0, 4, 2));
  EXPECT_THROW(ReadVertexMap(dir + "/zero.txt", 3, 4), InputError);  // 4 out of range
  EXPECT_THROW(ReadVertexMap(dir + "/zero.txt", 2, 5), InputError);  // row count
  WriteText(dir + "/one.txt", "1\n5\n3\n");
  EXPECT_EQ(ReadVertexMap(dir + "/one.txt", 3, 5, true), Eigen::Vector3i(0, 4, 2));
  WriteVertexMap(dir + "/w.txt", Eigen::Vector3i(3, 1, 2));
  EXPECT_EQ(ReadVertexMap(dir + "/w.txt", 3, 4), Eigen::Vector3i(3, 1, 2));
}

TEST(MapIo, LandmarkFormats) {
  const std::string dir = testing::MakeTempDir("landmarks");
  WriteText(dir + "/s.vts", "12 0.1 0.2 0.3\n0 1 2 3\n");
  EXPECT_EQ(ReadVts(dir + "/s.vts", 20), (std::vector<int>{12, 0}));
  WriteText(dir + "/f.vts", "13\n1\n");
  EXPECT_EQ(ReadVts(dir + "/f.vts", 20), (std::vector<int>{12, 0}));
  EXPECT_THROW(ReadFaustVts(dir + "/f.vts", 12), InputError);  // 13 is 1-based 12: out of range
  WriteText(dir + "/p.txt", "# pairs\n0 5\n3 1\n");
  EXPECT_EQ(ReadLandmarkPairs(dir + "/p.txt", 4, 6),
            (std::vector<std::pair<int, int>>{{0, 5}, {3, 1}}));
  EXPECT_THROW(ReadLandmarkPairs(dir + "/p.txt", 3, 6), InputError);
}

TEST(SurfaceMap, ApplySparseAndVertexMap) {
  const TriangleMesh target = MakeGrid(3, 2);
  SurfaceMap map = SurfaceMap::FromVertexMap(Eigen::Vector3i(0, 5, 11), target.F());
  EXPECT_EQ(map.ToVertexMap(target), Eigen::Vector3i(0, 5, 11));
  map[1].bary << 0.2, 0.3, 0.5;
  const Vertices applied = map.Apply(target.V(), target.F());
  const Eigen::SparseMatrix<double> P = map.ToSparse(target.F(), target.num_vertices());
  const Eigen::MatrixXd via_sparse = P * Eigen::MatrixXd(target.V());
  EXPECT_LT((Eigen::MatrixXd(applied) - via_sparse).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(applied.row(2), target.V().row(11));
  EXPECT_NO_THROW(map.Check(target.num_faces()));
  map[0].face = target.num_faces();
  EXPECT_THROW(map.Check(target.num_faces()), InputError);
}

TEST(MapIoData, GroundTruthFilesParse) {
  LIBMATCH_REQUIRE_SHARED_DATA(data);
  const LoadedMesh a = LoadMesh(data + "/faust_r/off/tr_reg_000.off");
  const std::vector<int> gt =
      ReadVts(data + "/faust_r/corres/tr_reg_000.vts", a.mesh.num_vertices());
  EXPECT_EQ(gt.size(), 5000u);
  const LoadedMesh s = LoadMesh(data + "/shrec07/meshes/201.off");
  const std::vector<int> lm = ReadVts(data + "/shrec07/landmarks/201.vts", s.mesh.num_vertices());
  EXPECT_EQ(lm.size(), 7u);  // plier: 7 features (c11.info)
}

}  // namespace
}  // namespace libmatch
