#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>
#include <string>

#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/multiscale/mesh_hierarchy.h"
#include "libmatch/multiscale/prolongation.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// Every coarse vertex is exactly the finer vertex it names (so it lies on the finer surface).
void ExpectVerticesOnFiner(const MeshLevel& level, const TriangleMesh& finer,
                           const TriangleMesh& full) {
  ASSERT_EQ(level.finer_vertex.size(), level.mesh.num_vertices());
  for (int c = 0; c < level.mesh.num_vertices(); ++c) {
    EXPECT_EQ(level.mesh.V().row(c), finer.V().row(level.finer_vertex(c))) << "coarse vertex " << c;
    EXPECT_EQ(level.mesh.V().row(c), full.V().row(level.full_vertex(c))) << "coarse vertex " << c;
  }
  EXPECT_EQ(level.finer_on_this.size(), finer.num_vertices());
  level.finer_on_this.Check(level.mesh.num_faces());
}

void ExpectSameTopology(const TriangleMesh& coarse, const TriangleMesh& fine) {
  EXPECT_EQ(coarse.num_components(), fine.num_components());
  EXPECT_EQ(coarse.genus(), fine.genus());
  EXPECT_EQ(coarse.boundary_loops().size(), fine.boundary_loops().size());
}

TEST(MeshHierarchy, LevelsKeepGenusAndVertexCounts) {
  for (const TriangleMesh& full : {MakeIcosphere(3), MakeTorus(40, 20)}) {
    const MeshHierarchy h(full, {80, 300}, {});
    ASSERT_EQ(h.num_levels(), 3);
    EXPECT_EQ(h.mesh(0).num_vertices(), 80);
    EXPECT_EQ(h.mesh(1).num_vertices(), 300);
    EXPECT_EQ(&h.mesh(2), &full);
    for (int l = 0; l < 2; ++l) {
      ExpectSameTopology(h.mesh(l), full);
      ExpectVerticesOnFiner(h.coarse(l), h.mesh(l + 1), full);
    }
  }
}

TEST(MeshHierarchy, LevelsKeepBoundaries) {
  const TriangleMesh full = MakeGrid(30, 24);
  ASSERT_EQ(full.boundary_loops().size(), 1u);
  const MeshHierarchy h(full, {60, 250}, {});
  for (int l = 0; l < 2; ++l) {
    ExpectSameTopology(h.mesh(l), full);
    ExpectVerticesOnFiner(h.coarse(l), h.mesh(l + 1), full);
    // Boundary vertices are kept over interior ones: the coarse boundary is on the fine boundary.
    for (const std::vector<int>& loop : h.mesh(l).boundary_loops())
      for (int c : loop) {
        const double x = h.mesh(l).V()(c, 0), y = h.mesh(l).V()(c, 1);
        EXPECT_TRUE(x == 0 || x == 1 || y == 0 || y == 1)
            << "coarse boundary vertex at " << x << ", " << y;
      }
  }
}

TEST(MeshHierarchy, LandmarksSurviveSimplification) {
  const TriangleMesh full = MakeIcosphere(3);  // 642 vertices
  // Include two neighbours (an edge between two kept vertices must not collapse).
  const std::vector<int> landmarks = {0, 17, 300, 641, full.F()(5, 0), full.F()(5, 1)};
  const MeshHierarchy h(full, {40, 150}, landmarks);
  for (int l = 0; l < h.num_levels(); ++l) {
    const std::vector<int> at_level = h.LevelVertices(l, landmarks);
    ASSERT_EQ(at_level.size(), landmarks.size());
    for (size_t k = 0; k < landmarks.size(); ++k)
      EXPECT_EQ(h.mesh(l).V().row(at_level[k]), full.V().row(landmarks[k]))
          << "level " << l << " landmark " << k;
  }
  ExpectSameTopology(h.mesh(0), full);
}

// Distances of the finer vertices to their closest points on the coarse level.
Eigen::VectorXd DistancesToCoarse(const MeshLevel& level, const TriangleMesh& finer) {
  return (ProlongPositions(level, level.mesh.V()) - finer.V()).rowwise().norm();
}

// The quadric cost keeps the shape: on the spot cow (ears, horns, legs) a 300-vertex level lies
// closer to the input surface than one made by collapsing the shortest edges first.
TEST(MeshHierarchy, QuadricSimplificationStaysCloserToTheSurfaceThanEdgeLength) {
  const TriangleMesh full =
      LoadMesh(std::string(LIBMATCH_SOURCE_DIR) + "/data/example/spot.obj").mesh;
  const MeshLevel quadric = SimplifyLevel(full, 300, {}, 1, CollapseCost::kQuadric);
  const MeshLevel shortest = SimplifyLevel(full, 300, {}, 1, CollapseCost::kEdgeLength);
  for (const MeshLevel* level : {&quadric, &shortest}) {
    EXPECT_EQ(level->mesh.num_vertices(), 300);
    ExpectSameTopology(level->mesh, full);
    ExpectVerticesOnFiner(*level, full, full);
  }
  const Eigen::VectorXd q = DistancesToCoarse(quadric, full), e = DistancesToCoarse(shortest, full);
  std::printf(
      "distance to the 300-vertex level: quadric mean %.5f max %.5f, edge length mean "
      "%.5f max %.5f\n",
      q.mean(), q.maxCoeff(), e.mean(), e.maxCoeff());
  EXPECT_LT(q.mean(), 0.5 * e.mean());          // measured 0.36
  EXPECT_LT(q.maxCoeff(), 0.5 * e.maxCoeff());  // measured 0.29
}

TEST(MeshHierarchy, RejectsBadVertexCounts) {
  const TriangleMesh full = MakeIcosphere(2);  // 162 vertices
  EXPECT_THROW(MeshHierarchy(full, {100, 50}, {}), InputError);
  EXPECT_THROW(MeshHierarchy(full, {162}, {}), InputError);
  EXPECT_THROW(MeshHierarchy(full, {2}, {}), InputError);
}

// The four corners of the unit square grid (kept, so every level covers the same square).
std::vector<int> Corners(const TriangleMesh& grid) {
  std::vector<int> corners;
  for (int i = 0; i < grid.num_vertices(); ++i) {
    const double x = grid.V()(i, 0), y = grid.V()(i, 1);
    if ((x == 0 || x == 1) && (y == 0 || y == 1)) corners.push_back(i);
  }
  return corners;
}

// On a plane, barycentric interpolation reproduces affine maps, and closest points are exact: a
// map that is exact on the coarse level (the restriction of an exact fine map) prolongs to the
// exact fine map, even though source and target hierarchies have different connectivity.
TEST(Prolongation, ExactMapStaysExactOnSubdividedPlane) {
  const TriangleMesh source = MakeGrid(32, 32);
  Vertices sheared = source.V();  // the target: an affine image, same vertex ids
  sheared.col(0) = 2.0 * source.V().col(0) + 0.3 * source.V().col(1);
  sheared.col(1) = 0.5 * source.V().col(1);
  const TriangleMesh target = source.WithVertices(sheared);
  const MeshHierarchy hs(source, {120}, Corners(source));
  const MeshHierarchy ht(target, {90}, Corners(source));
  ASSERT_NE(hs.mesh(0).num_faces(), ht.mesh(0).num_faces())
      << "the test wants different coarse meshes";

  Eigen::VectorXi identity(source.num_vertices());
  std::iota(identity.data(), identity.data() + identity.size(), 0);
  const SurfaceMap exact = SurfaceMap::FromVertexMap(identity, target.F());
  const SurfaceMap coarse = RestrictMap(hs.coarse(0).full_vertex, target, ht.mesh(0), exact);
  const Vertices coarse_images = coarse.Apply(ht.mesh(0).V(), ht.mesh(0).F());
  for (int c = 0; c < coarse_images.rows(); ++c)
    EXPECT_LT((coarse_images.row(c) - sheared.row(hs.coarse(0).full_vertex(c))).norm(), 1e-12);

  const SurfaceMap prolonged = ProlongMap(hs.coarse(0), ht.mesh(0), target, coarse);
  const Vertices images = prolonged.Apply(target.V(), target.F());
  EXPECT_LT((images - sheared).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(prolonged.ToVertexMap(target), identity);

  // Deformed positions: an affine deformation of the coarse source prolongs to the same
  // deformation of the fine source.
  auto deform = [](const Vertices& X) {
    Vertices Y = X;
    Y.col(2) = 0.2 * X.col(0) - 0.1 * X.col(1);
    Y.col(0) = X.col(0).array() + 0.5;
    return Y;
  };
  EXPECT_LT((ProlongPositions(hs.coarse(0), deform(hs.mesh(0).V())) - deform(source.V()))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
}

// On a curved surface the prolonged identity is exact at the surviving vertices and off by at most
// a fraction of an edge elsewhere.
TEST(Prolongation, IdentityOnSphereIsCloseAndExactAtCoarseVertices) {
  const TriangleMesh full = MakeIcosphere(3);
  const MeshHierarchy h(full, {160}, {});
  const MeshLevel& level = h.coarse(0);
  Eigen::VectorXi identity(level.mesh.num_vertices());
  std::iota(identity.data(), identity.data() + identity.size(), 0);
  const SurfaceMap prolonged =
      ProlongMap(level, level.mesh, full, SurfaceMap::FromVertexMap(identity, level.mesh.F()));
  const Vertices images = prolonged.Apply(full.V(), full.F());
  const double edge = (full.V().row(full.edges()(0, 0)) - full.V().row(full.edges()(0, 1))).norm();
  for (int i = 0; i < full.num_vertices(); ++i)
    EXPECT_LT((images.row(i) - full.V().row(i)).norm(), 0.25 * edge);
  for (int c = 0; c < level.mesh.num_vertices(); ++c)
    EXPECT_LT((images.row(level.finer_vertex(c)) - full.V().row(level.finer_vertex(c))).norm(),
              1e-12);
}

}  // namespace
}  // namespace libmatch
