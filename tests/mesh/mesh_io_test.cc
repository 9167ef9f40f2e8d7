#include "libmatch/mesh/mesh_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

std::string WriteText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Expects an InputError whose message contains every fragment.
template <typename F>
void ExpectInputError(F&& f, std::initializer_list<const char*> fragments) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    for (const char* fragment : fragments)
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
          << "message '" << e.what() << "' lacks '" << fragment << "'";
  }
}

class MeshIoTest : public ::testing::Test {
 protected:
  std::string dir_ =
      testing::MakeTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
};

TEST_F(MeshIoTest, RoundTripEveryFormat) {
  const TriangleMesh m = MakeTorus(9, 7, 1.3, 0.4);
  for (const char* name : {"a.off", "a.obj", "a.ply"})
    for (bool binary : {false, true}) {
      const std::string path = dir_ + "/" + name;
      WriteMesh(path, m.V(), m.F(), binary);
      const MeshData back = ReadMesh(path);
      EXPECT_EQ(back.F, m.F()) << name;
      EXPECT_EQ(back.V, m.V()) << name << " must round-trip exactly (%.17g)";
    }
  // No temporary files left behind.
  for (const auto& entry : std::filesystem::directory_iterator(dir_))
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
}

TEST_F(MeshIoTest, ObjCornerFormsCrlfAndNegativeIndices) {
  const std::string path =
      WriteText(dir_, "q.obj",
                "# comment\r\nv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 1 1 0\r\n"
                "vt 0 0\r\nvn 0 0 1\r\n"
                "f 1//1 2//1 3//1\r\nf 2/1/1 4/1/1 3/1/1\r\nf -4/1 -3/1 -1/1\r\n");
  const MeshData m = ReadMesh(path);
  ASSERT_EQ(m.F.rows(), 3);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(1, 3, 2));
  EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(0, 1, 3));
  EXPECT_EQ(m.V(3, 0), 1.0);
}

TEST_F(MeshIoTest, BinaryBigEndianPly) {
  const std::string path = dir_ + "/be.ply";
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int "
         "vertex_indices\n"
         "end_header\n";
  auto put_be = [&](const void* p, int n) {
    const unsigned char* b = static_cast<const unsigned char*>(p);
    for (int i = n - 1; i >= 0; --i) out.put(static_cast<char>(b[i]));
  };
  const float xyz[3][3] = {{0, 0, 0}, {2.5f, 0, 0}, {0, 1, -1}};
  for (const auto& p : xyz) {
    for (float c : p) put_be(&c, 4);
    out.put(static_cast<char>(200));
  }
  out.put(3);
  for (int32_t id : {0, 1, 2}) put_be(&id, 4);
  out.close();
  const MeshData m = ReadMesh(path);
  EXPECT_EQ(m.V(1, 0), 2.5);
  EXPECT_EQ(m.V(2, 2), -1.0);
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
}

// Every PLY scalar type, in both spellings, as coordinates and as ignored extra properties.
TEST_F(MeshIoTest, BinaryPlyScalarTypes) {
  const std::string path = dir_ + "/types.ply";
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty short x\n"
         "property uint32 y\nproperty float64 z\nproperty char a\nproperty uint8 b\n"
         "property ushort c\nproperty int32 d\nproperty float e\nproperty int8 f\n"
         "element face 1\nproperty list uchar uint vertex_indices\nend_header\n";
  auto put = [&](auto value) { out.write(reinterpret_cast<const char*>(&value), sizeof(value)); };
  const int16_t x[3] = {-300, 7, 0};
  const uint32_t y[3] = {0, 4000000000u, 1};
  const double z[3] = {0.125, -1e300, 2};
  for (int v = 0; v < 3; ++v) {
    put(x[v]), put(y[v]), put(z[v]);
    put(int8_t{-5}), put(uint8_t{250}), put(uint16_t{65000}), put(int32_t{-70000}), put(1.5f);
    put(int8_t{-128});
  }
  put(uint8_t{3});
  for (uint32_t id : {0u, 1u, 2u}) put(id);
  out.close();
  const MeshData m = ReadMesh(path);
  for (int v = 0; v < 3; ++v) {
    EXPECT_EQ(m.V(v, 0), x[v]);
    EXPECT_EQ(m.V(v, 1), y[v]);
    EXPECT_EQ(m.V(v, 2), z[v]);
  }
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
}

TEST_F(MeshIoTest, TruncatedBinaryPly) {
  const TriangleMesh m = MakeIcosphere(1);
  const std::string path = dir_ + "/t.ply";
  WriteMesh(path, m.V(), m.F(), true);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 7);
  ExpectInputError([&] { ReadMesh(path); }, {"t.ply", "truncated", "face"});
}

TEST_F(MeshIoTest, EmptyFile) {
  for (const char* name : {"e.off", "e.obj", "e.ply"}) {
    const std::string path = WriteText(dir_, name, "");
    ExpectInputError([&] { ReadMesh(path); }, {name});
  }
}

TEST_F(MeshIoTest, NonTriangleFacesRejectedOrTriangulatedOnRequest) {
  const std::string path =
      WriteText(dir_, "quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  ExpectInputError([&] { ReadMesh(path); }, {"quad.off:7", "4 corners"});
  ReadOptions options;
  options.triangulate = true;
  const MeshData m = ReadMesh(path, options);
  EXPECT_EQ(m.F.rows(), 2);
}

TEST_F(MeshIoTest, IndexOutOfRange) {
  const std::string off = WriteText(dir_, "r.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  ExpectInputError([&] { ReadMesh(off); }, {"r.off:6", "vertex id 3 out of range"});
  const std::string obj = WriteText(dir_, "r.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  ExpectInputError([&] { ReadMesh(obj); }, {"r.obj:4", "only 3 vertices"});
  Faces F(1, 3);
  F << 0, 1, 5;
  EXPECT_FALSE(ValidateMesh(Vertices::Zero(3, 3), F).ok());
}

TEST_F(MeshIoTest, NanCoordinates) {
  const std::string path = WriteText(dir_, "n.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  ExpectInputError([&] { ReadMesh(path); }, {"n.off:4", "NaN"});
  const std::string obj = WriteText(dir_, "n.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n");
  ExpectInputError([&] { ReadMesh(obj); }, {"n.obj:2", "NaN or infinite"});
}

TEST_F(MeshIoTest, CoordinatesThatWouldOverflow) {
  const std::string path =
      WriteText(dir_, "huge.off", "OFF\n3 1 0\n0 0 0\n1e150 0 0\n0 1 0\n3 0 1 2\n");
  ExpectInputError([&] { LoadMesh(path); }, {"huge.off", "vertex 1", "rescale"});
  const std::string fine =
      WriteText(dir_, "large.off", "OFF\n3 1 0\n0 0 0\n1e90 0 0\n0 1e90 0\n3 0 1 2\n");
  EXPECT_EQ(LoadMesh(fine).mesh.num_vertices(), 3);
}

TEST_F(MeshIoTest, NonManifoldEdge) {
  const std::string path =
      WriteText(dir_, "ne.off",
                "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  ExpectInputError([&] { LoadMesh(path); }, {"ne.off", "non-manifold edge (0, 1)", "3 faces"});
}

TEST_F(MeshIoTest, NonManifoldVertex) {
  // Two triangles touching at vertex 0 only (a bow tie).
  const std::string path = WriteText(
      dir_, "nv.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n");
  ExpectInputError([&] { LoadMesh(path); }, {"nv.off", "non-manifold vertex 0", "2 separate fans"});
}

TEST_F(MeshIoTest, InconsistentOrientation) {
  const std::string path =
      WriteText(dir_, "o.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n");
  ExpectInputError([&] { LoadMesh(path); }, {"o.off", "inconsistent orientation", "(1, 2)"});
}

TEST_F(MeshIoTest, UnreferencedVerticesReportedAndRemovedOnRequest) {
  const std::string path =
      WriteText(dir_, "u.off", "OFF\n4 1 0\n0 0 0\n9 9 9\n1 0 0\n0 1 0\n3 0 2 3\n");
  ExpectInputError([&] { LoadMesh(path); }, {"u.off", "1 unreferenced vertices", "1"});
  LoadOptions options;
  options.remove_unreferenced = true;
  const LoadedMesh m = LoadMesh(path, options);
  EXPECT_EQ(m.mesh.num_vertices(), 3);
  EXPECT_EQ(m.original_vertex, (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(m.mesh.F().row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.mesh.V().row(1), Eigen::RowVector3d(1, 0, 0));
}

TEST_F(MeshIoTest, ZeroAreaFacesAreRefusedWithCountAndFile) {
  // One rule for every program: the membrane energy is undefined on a zero-area face.
  const std::string path =
      WriteText(dir_, "z.off",
                "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n1.5 0 0\n3 0 1 2\n3 1 3 4\n3 1 4 2\n");
  const MeshData data = ReadMesh(path);
  const MeshReport report = ValidateMesh(data.V, data.F);
  EXPECT_FALSE(report.ok());
  EXPECT_EQ(report.zero_area_faces, 1);
  ExpectInputError([&] { LoadMesh(path); }, {"z.off", "1 zero-area faces (1)"});
}

TEST_F(MeshIoTest, MisleadingInputsGetPreciseMessages) {
  // A directory is not "an empty file".
  ExpectInputError([&] { ReadMesh(dir_); }, {"is a directory"});
  std::filesystem::create_directories(dir_ + "/folder.off");
  ExpectInputError([&] { LoadMesh(dir_ + "/folder.off"); }, {"folder.off", "is a directory"});
  // A UTF-8 byte-order mark does not swallow the first vertex.
  const std::string bom =
      WriteText(dir_, "bom.obj", "\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(ReadMesh(bom).V.rows(), 3);
  const std::string bom_off =
      WriteText(dir_, "bom.off", "\xEF\xBB\xBFOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(ReadMesh(bom_off).F.rows(), 1);
  // Header counts that disagree with the file are named as such.
  const std::string few_vertices =
      WriteText(dir_, "fv.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0.5 0.5 1\n3 0 1 2\n");
  ExpectInputError([&] { ReadMesh(few_vertices); },
                   {"fv.off:6", "face 0", "header announces 3 vertices"});
  const std::string integer_vertex =
      WriteText(dir_, "iv.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n0 1 1\n3 0 1 2\n");
  ExpectInputError([&] { ReadMesh(integer_vertex); },
                   {"iv.off:6", "0 corners", "header announces 3 vertices"});
  const std::string few_faces =
      WriteText(dir_, "ff.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n");
  ExpectInputError([&] { ReadMesh(few_faces); }, {"ff.off:8", "after the last of the 1 faces"});
  const std::string junk =
      WriteText(dir_, "junk.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\nthis is junk\n");
  ExpectInputError([&] { ReadMesh(junk); }, {"junk.off:7", "unexpected content"});
  // Counts beyond an int are refused, not wrapped.
  const std::string huge = WriteText(dir_, "huge.off", "OFF\n99999999999 1 0\n0 0 0\n");
  ExpectInputError([&] { ReadMesh(huge); }, {"huge.off:2", "counts must be integers"});
  const std::string huge_ply =
      WriteText(dir_, "huge.ply",
                "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\n"
                "end_header\n");
  ExpectInputError([&] { ReadMesh(huge_ply); }, {"huge.ply:3", "malformed element line"});
  // A NaN vertex id in a binary PLY is refused (it used to be cast to int).
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  ply.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  ply += '\3';
  const float ids[3] = {0, 1, std::nanf("")};
  ply.append(reinterpret_cast<const char*>(ids), sizeof ids);
  const std::string nan_ply = WriteText(dir_, "nan.ply", ply);
  ExpectInputError([&] { ReadMesh(nan_ply); }, {"nan.ply", "face 0", "out of range"});
}

TEST_F(MeshIoTest, UnknownExtension) {
  const std::string path = WriteText(dir_, "a.stl", "solid");
  ExpectInputError([&] { ReadMesh(path); }, {"a.stl", "unknown mesh format"});
  ExpectInputError([&] { ReadMesh(dir_ + "/missing.off"); }, {"missing.off", "cannot open"});
}

TEST(MeshIoData, SharedModelsParse) {
  LIBMATCH_REQUIRE_SHARED_DATA(data);
  for (const char* name : {"models/spot.obj", "models/bunny.off", "faust_r/off/tr_reg_000.off",
                           "faust_r/off/tr_reg_010.off", "shrec07/meshes/201.off"}) {
    const LoadedMesh m = LoadMesh(data + "/" + name);
    EXPECT_GT(m.mesh.num_vertices(), 100) << name;
    EXPECT_EQ(m.mesh.genus(), 0) << name;
    EXPECT_TRUE(m.mesh.boundary_loops().empty()) << name;
  }
  // cow.obj really has a pinched vertex; it must be reported, not silently accepted.
  ExpectInputError([&] { LoadMesh(data + "/models/cow.obj"); },
                   {"cow.obj", "non-manifold vertex 253"});
}

}  // namespace
}  // namespace libmatch
