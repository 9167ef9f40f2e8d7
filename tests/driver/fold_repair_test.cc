#include "libmatch/driver/fold_repair.h"

#include <gtest/gtest.h>

#include <vector>

#include "libmatch/eval/distortion.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/projection/projector.h"

namespace libmatch {
namespace {

SurfaceMap Identity(const TriangleMesh& mesh) {
  return SurfaceMap::FromVertexMap(
      Eigen::VectorXi::LinSpaced(mesh.num_vertices(), 0, mesh.num_vertices() - 1), mesh.F());
}

// The identity self-map of `mesh` with the images of `moved` pushed 1.8 edge lengths past their
// neighbour `towards[i]` and projected back onto the mesh: the triangles around them fold over.
SurfaceMap FoldedIdentity(const TriangleMesh& mesh, const std::vector<int>& moved,
                          const std::vector<int>& towards) {
  SurfaceMap P = Identity(mesh);
  Vertices points(static_cast<int>(moved.size()), 3);
  for (size_t k = 0; k < moved.size(); ++k)
    points.row(static_cast<int>(k)) =
        mesh.V().row(moved[k]) + 1.8 * (mesh.V().row(towards[k]) - mesh.V().row(moved[k]));
  const SurfaceMap projected = ProjectOnce(points, mesh.V(), mesh.F(), 1);
  for (size_t k = 0; k < moved.size(); ++k) P[moved[k]] = projected[static_cast<int>(k)];
  return P;
}

int NeighbourOf(const TriangleMesh& mesh, int v) {
  for (int e = 0; e < mesh.num_edges(); ++e) {
    if (mesh.edges()(e, 0) == v) return mesh.edges()(e, 1);
    if (mesh.edges()(e, 1) == v) return mesh.edges()(e, 0);
  }
  return -1;
}

TEST(FoldRepair, UnfoldsLocalFoldsAndLeavesTheRestAlone) {
  const TriangleMesh sphere = MakeIcosphere(3);
  const std::vector<int> moved = {5, 200};
  const std::vector<int> towards = {NeighbourOf(sphere, 5), NeighbourOf(sphere, 200)};
  const SurfaceMap folded = FoldedIdentity(sphere, moved, towards);
  const OrientationCheck before = CheckOrientation(sphere, sphere, folded);
  ASSERT_GT(before.num_flipped + before.num_degenerate, 0);

  FoldRepairStats stats;
  const SurfaceMap repaired = RepairFolds(sphere, sphere, folded, {8, 10, 1}, &stats);
  const OrientationCheck after = CheckOrientation(sphere, sphere, repaired);
  EXPECT_EQ(stats.flipped_before, before.num_flipped);
  EXPECT_EQ(stats.degenerate_before, before.num_degenerate);
  EXPECT_EQ(after.num_flipped, 0);
  EXPECT_EQ(after.num_degenerate, 0);
  EXPECT_EQ(stats.flipped_after, 0);
  EXPECT_GE(stats.rounds_accepted, 1);
  // Only rows near the folds move (a few rings of 642 vertices), and the moved images come back
  // close to where the unfolded identity puts them (the mean edge length here is ≈ 0.19).
  EXPECT_GT(stats.rows_changed, 0);
  EXPECT_LT(stats.rows_changed, 120);
  const Vertices images = repaired.Apply(sphere.V(), sphere.F());
  for (int v : moved) EXPECT_LT((images.row(v) - sphere.V().row(v)).norm(), 0.1) << v;
  int far_rows_kept = 0, far_rows = 0;
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    if ((sphere.V().row(v) - sphere.V().row(5)).norm() < 1.0 ||
        (sphere.V().row(v) - sphere.V().row(200)).norm() < 1.0)
      continue;
    ++far_rows;
    far_rows_kept += repaired[v].face == folded[v].face && repaired[v].bary == folded[v].bary;
  }
  EXPECT_GT(far_rows, 100);
  EXPECT_EQ(far_rows_kept, far_rows);
}

TEST(FoldRepair, KeepsAFoldFreeMapExactly) {
  const TriangleMesh sphere = MakeIcosphere(2);
  const SurfaceMap P = Identity(sphere);
  FoldRepairStats stats;
  const SurfaceMap repaired = RepairFolds(sphere, sphere, P, {}, &stats);
  EXPECT_EQ(stats.rows_changed, 0);
  EXPECT_EQ(stats.rounds_accepted, 0);
  EXPECT_EQ(stats.flipped_before, 0);
  for (int v = 0; v < P.size(); ++v) EXPECT_EQ(repaired[v].face, P[v].face);
}

TEST(FoldRepair, NeverAddsFlipsToAMirroredMap) {
  // Every triangle of a mirror image is flipped; local averaging cannot undo that, and the repair
  // must not make it worse.
  const TriangleMesh sphere = MakeIcosphere(2);
  Vertices mirrored = sphere.V();
  mirrored.col(0) *= -1.0;
  const SurfaceMap P = ProjectOnce(mirrored, sphere.V(), sphere.F(), 1);
  FoldRepairStats stats;
  const SurfaceMap repaired = RepairFolds(sphere, sphere, P, {3, 5, 1}, &stats);
  EXPECT_GT(stats.flipped_before, sphere.num_faces() / 2);
  EXPECT_LE(CheckOrientation(sphere, sphere, repaired).num_flipped, stats.flipped_before);
  EXPECT_EQ(stats.flipped_after, CheckOrientation(sphere, sphere, repaired).num_flipped);
}

TEST(FoldRepair, ZeroRoundsIsTheIdentity) {
  const TriangleMesh sphere = MakeIcosphere(2);
  const SurfaceMap folded = FoldedIdentity(sphere, {3}, {NeighbourOf(sphere, 3)});
  FoldRepairStats stats;
  const SurfaceMap repaired = RepairFolds(sphere, sphere, folded, {0, 10, 1}, &stats);
  EXPECT_EQ(stats.rows_changed, 0);
  EXPECT_EQ(stats.flipped_after, stats.flipped_before);
}

}  // namespace
}  // namespace libmatch
