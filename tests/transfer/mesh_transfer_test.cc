#include "libmatch/transfer/mesh_transfer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

// The n×m quads of a torus (vertex (i, j) = row i·m + j, as MakeTorus numbers them); every
// `split`-th quad is cut into two triangles, so the mesh is mixed.
PolygonMeshData TorusPolygons(int n, int m, double R, double r, int split) {
  PolygonMeshData mesh;
  mesh.V = MakeTorus(n, m, R, r).V();
  auto id = [&](int i, int j) { return ((i + n) % n) * m + (j + m) % m; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (split > 0 && (i * m + j) % split == 0) {
        mesh.faces.push_back({a, b, c});
        mesh.faces.push_back({a, c, d});
      } else {
        mesh.faces.push_back({a, b, c, d});
      }
    }
  return mesh;
}

double MaxDistanceTo(const Vertices& points, const TriangleMesh& surface) {
  const SurfaceMap closest = ProjectOnce(points, surface.V(), surface.F(), 1);
  double worst = 0.0;
  for (int i = 0; i < points.rows(); ++i)
    worst = std::max(worst, (closest[i].Evaluate(surface.V(), surface.F()) - points.row(i)).norm());
  return worst;
}

SurfaceMap IdentityMap(const TriangleMesh& mesh) {
  Eigen::VectorXi ids(mesh.num_vertices());
  std::iota(ids.data(), ids.data() + ids.size(), 0);
  return SurfaceMap::FromVertexMap(ids, mesh.F());
}

TEST(MeshTransfer, IdentityMapKeepsTheMesh) {
  const TriangleMesh source = MakeTorus(24, 12);
  const PolygonMeshData quads = TorusPolygons(24, 12, 1.0, 0.35, 5);  // on the source's vertices
  const MeshTransfer transfer(source, quads.V, 1);
  EXPECT_LT(transfer.max_snap_distance(), 1e-12);
  const Vertices carried = transfer.Carry(IdentityMap(source), source);
  EXPECT_LT((carried - quads.V).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MeshTransfer, OffSurfaceVerticesAreSnappedAndLandOnTheTarget) {
  const TriangleMesh source = MakeTorus(24, 12);
  // A coarser quad-dominant mesh of the smooth torus: its vertices lie off the triangulated source.
  const PolygonMeshData coarse = TorusPolygons(10, 5, 1.0, 0.35, 3);
  const MeshTransfer transfer(source, coarse.V, 1);
  EXPECT_GT(transfer.max_snap_distance(), 1e-4);
  EXPECT_LT(transfer.max_snap_distance(), 0.02);
  // Identity: the snapped positions, on the source.
  const Vertices snapped = transfer.Carry(IdentityMap(source), source);
  EXPECT_LT(MaxDistanceTo(snapped, source), 1e-12);
  EXPECT_LE((snapped - coarse.V).rowwise().norm().maxCoeff(), transfer.max_snap_distance() + 1e-12);

  // A target triangulated differently (a slightly fatter torus), with a map from closest points.
  const TriangleMesh target = MakeTorus(31, 17, 1.0, 0.4);
  const SurfaceMap P = ProjectOnce(source.V(), target.V(), target.F(), 1);
  const Vertices carried = TransferMeshVertices(source, coarse.V, P, target);
  ASSERT_EQ(carried.rows(), coarse.V.rows());
  EXPECT_LT(MaxDistanceTo(carried, target), 1e-12);
  // P is the closest-point map, so M's vertices land near their own closest points on T (up to
  // the blending of P's images over a source face); the map moves them by about 0.05 here.
  const SurfaceMap direct = ProjectOnce(coarse.V, target.V(), target.F(), 1);
  double worst = 0.0;
  for (int i = 0; i < carried.rows(); ++i)
    worst = std::max(worst, (direct[i].Evaluate(target.V(), target.F()) - carried.row(i)).norm());
  EXPECT_LT(worst, 0.025);  // measured 0.017, the size of the source's chord error
  EXPECT_GT((carried - coarse.V).rowwise().norm().maxCoeff(), 0.04);
}

TEST(MeshTransfer, AMapOfTheWrongSizeIsAnInputError) {
  const TriangleMesh source = MakeTorus(12, 6), target = MakeTorus(10, 5);
  const MeshTransfer transfer(source, source.V(), 1);
  EXPECT_THROW(transfer.Carry(IdentityMap(target), target), InputError);
}

TEST(PolygonMeshIo, RoundTripKeepsPolygons) {
  const std::string dir = testing::MakeTempDir("polygon_io");
  const PolygonMeshData mesh = TorusPolygons(6, 4, 1.0, 0.35, 4);
  for (const std::string ext : {"obj", "off"}) {
    WritePolygonMesh(dir + "/m." + ext, mesh.V, mesh.faces);
    const PolygonMeshData back = ReadPolygonMesh(dir + "/m." + ext);
    EXPECT_EQ(back.V, mesh.V) << ext;
    EXPECT_EQ(back.faces, mesh.faces) << ext;
  }
  EXPECT_THROW(WritePolygonMesh(dir + "/m.ply", mesh.V, mesh.faces), InputError);
  // ReadMesh still refuses the quads unless asked to triangulate.
  EXPECT_THROW(ReadMesh(dir + "/m.obj"), InputError);
}

}  // namespace
}  // namespace libmatch
