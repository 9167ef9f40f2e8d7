#include "libmatch/mesh/reorder.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "libmatch/mesh/generators.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

// Share of the edges (i, j) with |i − j| < 64: neighbours close in memory.
double ShareOfShortEdges(const TriangleMesh& mesh) {
  int short_edges = 0;
  for (int e = 0; e < mesh.num_edges(); ++e)
    short_edges += std::abs(mesh.edges()(e, 0) - mesh.edges()(e, 1)) < 64;
  return static_cast<double>(short_edges) / mesh.num_edges();
}

TEST(MeshReordering, KeepsTheSurfaceAndItsTopology) {
  std::mt19937 rng(3);
  const TriangleMesh mesh = testing::Shuffle(MakeTorus(80, 40), rng).mesh;
  const MeshReordering order = MeshReordering::Spatial(mesh);
  const TriangleMesh reordered = order.Apply(mesh);
  ASSERT_EQ(reordered.num_vertices(), mesh.num_vertices());
  ASSERT_EQ(reordered.num_faces(), mesh.num_faces());
  EXPECT_EQ(reordered.num_edges(), mesh.num_edges());
  EXPECT_EQ(reordered.hinges().size(), mesh.hinges().size());
  EXPECT_EQ(reordered.genus(), mesh.genus());
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    EXPECT_EQ(order.OriginalVertex(order.ReorderedVertex(v)), v);
    EXPECT_EQ(reordered.V().row(order.ReorderedVertex(v)), mesh.V().row(v));
  }
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const int g = order.ReorderedFace(f);
    EXPECT_EQ(order.OriginalFace(g), f);
    // Same corners in the same cyclic order (orientation kept), smallest new id first.
    EXPECT_LT((reordered.face_normals().row(g) - mesh.face_normals().row(f)).norm(), 1e-12);
    EXPECT_LT(reordered.F()(g, 0), reordered.F()(g, 1));
    EXPECT_LT(reordered.F()(g, 0), reordered.F()(g, 2));
    if (g > 0) {  // faces in order of their smallest corner
      EXPECT_LE(reordered.F()(g - 1, 0), reordered.F()(g, 0));
    }
  }
  // Neighbours end up close in memory (3,200 vertices: about 4 % of the shuffled edges are short).
  EXPECT_LT(ShareOfShortEdges(mesh), 0.1);
  EXPECT_GT(ShareOfShortEdges(reordered), 0.7)
      << ShareOfShortEdges(reordered) << " vs " << ShareOfShortEdges(mesh);
}

TEST(MeshReordering, DoesNotDependOnTheInputNumbering) {
  const TriangleMesh mesh = MakeIcosphere(3);
  std::mt19937 rng(7);
  const TriangleMesh shuffled = testing::Shuffle(mesh, rng).mesh;
  const TriangleMesh a = MeshReordering::Spatial(mesh).Apply(mesh);
  const TriangleMesh b = MeshReordering::Spatial(shuffled).Apply(shuffled);
  EXPECT_EQ(a.V(), b.V());
  EXPECT_EQ(a.F(), b.F());
}

TEST(MeshReordering, MapsAndRowsTranslateExactlyBothWays) {
  std::mt19937 rng(11);
  const TriangleMesh source = testing::Shuffle(MakeIcosphere(2), rng).mesh;
  const TriangleMesh target =
      testing::Shuffle(MakeIcosphere(3, 1.1), rng).mesh;  // another sphere, other triangulation
  const MeshReordering rows = MeshReordering::Spatial(source);
  const MeshReordering faces = MeshReordering::Spatial(target);
  const TriangleMesh target_reordered = faces.Apply(target);
  const SurfaceMap P = ProjectOnce(source.V(), target.V(), target.F());

  const SurfaceMap P_reordered = MapToReordered(P, rows, faces);
  const SurfaceMap back = MapToOriginal(P_reordered, rows, faces);
  ASSERT_EQ(back.size(), P.size());
  for (int i = 0; i < P.size(); ++i) {
    EXPECT_EQ(back[i].face, P[i].face);
    EXPECT_EQ(back[i].bary, P[i].bary);
    // Row ReorderedVertex(i) is the same point of the target.
    const SurfacePoint& q = P_reordered[rows.ReorderedVertex(i)];
    EXPECT_LT((q.Evaluate(target_reordered.V(), target_reordered.F()) -
               P[i].Evaluate(target.V(), target.F()))
                  .norm(),
              1e-15);
  }
  EXPECT_EQ(rows.RowsToOriginal(rows.RowsToReordered(source.V())), source.V());
  EXPECT_EQ(rows.RowsToReordered(source.V()), rows.Apply(source).V());
}

TEST(MeshReordering, RejectsMapsThatDoNotFit) {
  const TriangleMesh mesh = MakeIcosphere(1);
  const MeshReordering order = MeshReordering::Spatial(mesh);
  const SurfaceMap identity = ProjectOnce(mesh.V(), mesh.V(), mesh.F());
  EXPECT_THROW(MapToReordered(SurfaceMap({identity[0]}), order, order), InputError);
  SurfaceMap bad = identity;
  bad[3].face = mesh.num_faces();
  EXPECT_THROW(MapToReordered(bad, order, order), InputError);
  EXPECT_THROW(order.Apply(MakeIcosphere(2)), InputError);
}

TEST(MeshReordering, IdentityChangesNothing) {
  const TriangleMesh mesh = MakeTorus(8, 6);
  const TriangleMesh same = MeshReordering::Identity(mesh).Apply(mesh);
  EXPECT_EQ(same.V(), mesh.V());
  EXPECT_EQ(same.F(), mesh.F());
}

}  // namespace
}  // namespace libmatch
