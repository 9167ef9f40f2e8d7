#include "libmatch/mesh/submesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "libmatch/mesh/edge_path_distances.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

// A cap of the unit sphere around a vertex is a disc: one component, one boundary loop, the
// positions and faces of the whole mesh under the returned indices.
TEST(Submesh, SphereCapIsADiscWithConsistentIndices) {
  const TriangleMesh sphere = MakeIcosphere(3, 1.0);
  const int center = 0;
  const Submesh cap = ExtractSubmesh(sphere, FacesWithinRadius(sphere, center, 0.8));
  ASSERT_GT(cap.mesh.num_faces(), 20);
  EXPECT_LT(cap.mesh.num_faces(), sphere.num_faces() / 2);
  EXPECT_TRUE(ValidateMesh(cap.mesh.V(), cap.mesh.F()).ok());
  EXPECT_EQ(cap.mesh.num_components(), 1);
  EXPECT_EQ(cap.mesh.boundary_loops().size(), 1u);
  EXPECT_EQ(cap.mesh.euler_characteristic(), 1);
  ASSERT_EQ(static_cast<int>(cap.original_vertex.size()), cap.mesh.num_vertices());
  for (int i = 0; i < cap.mesh.num_vertices(); ++i)
    EXPECT_EQ(cap.mesh.V().row(i), sphere.V().row(cap.original_vertex[i]));
  for (int f = 0; f < cap.mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(cap.original_vertex[cap.mesh.F()(f, k)], sphere.F()(cap.original_face[f], k));
  // Every kept vertex lies within the radius along edges, hence within it in space.
  for (int v : cap.original_vertex)
    EXPECT_LE((sphere.V().row(v) - sphere.V().row(center)).norm(), 0.8);
}

TEST(Submesh, EdgePathDistancesAreShortestPaths) {
  const TriangleMesh grid = MakeGrid(6, 4, 5.0, 3.0);  // unit squares, split into triangles
  const Eigen::VectorXd d = EdgePathDistances(grid.V(), grid.F(), {0}).col(0);
  EXPECT_EQ(d[0], 0.0);
  for (int v = 0; v < grid.num_vertices(); ++v) {
    // Never shorter than the straight line, never longer than the axis-aligned path.
    const Eigen::RowVector3d delta = grid.V().row(v) - grid.V().row(0);
    EXPECT_GE(d[v], delta.norm() - 1e-12);
    EXPECT_LE(d[v], std::abs(delta.x()) + std::abs(delta.y()) + 1e-12);
  }
  EXPECT_THROW(EdgePathDistances(grid.V(), grid.F(), {grid.num_vertices()}), InputError);
  EXPECT_THROW(FacesWithinRadius(grid, -1, 1.0), InputError);
}

// Two selected faces of a grid touching at one vertex only: the part keeps one of them, so it is
// a manifold mesh; disconnected selections keep the larger group.
TEST(Submesh, BowTiesAndSmallComponentsAreDropped) {
  const TriangleMesh grid = MakeGrid(4, 4, 4.0, 4.0);
  std::vector<char> keep(grid.num_faces(), 0);
  // Find two faces sharing exactly one vertex.
  int f0 = -1, f1 = -1;
  for (int f = 0; f < grid.num_faces() && f1 < 0; ++f)
    for (int g = f + 1; g < grid.num_faces() && f1 < 0; ++g) {
      int shared = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) shared += grid.F()(f, a) == grid.F()(g, b);
      if (shared == 1) f0 = f, f1 = g;
    }
  ASSERT_GE(f1, 0);
  keep[f0] = keep[f1] = 1;
  const Submesh one = ExtractSubmesh(grid, keep);
  EXPECT_EQ(one.mesh.num_faces(), 1);

  std::vector<char> two(grid.num_faces(), 0);
  const std::vector<char> big = FacesWithinRadius(grid, 0, 1.5);
  int big_faces = 0;
  for (int f = 0; f < grid.num_faces(); ++f) big_faces += two[f] = big[f];
  two[grid.num_faces() - 1] = 1;  // a lone face in the far corner
  const Submesh part = ExtractSubmesh(grid, two);
  EXPECT_EQ(part.mesh.num_faces(), big_faces);
  EXPECT_EQ(part.mesh.num_components(), 1);
  EXPECT_TRUE(std::set<int>(part.original_face.begin(), part.original_face.end())
                  .count(grid.num_faces() - 1) == 0);
}

TEST(Submesh, BadSelectionsAreErrors) {
  const TriangleMesh sphere = MakeIcosphere(1, 1.0);
  EXPECT_THROW(ExtractSubmesh(sphere, std::vector<char>(sphere.num_faces(), 0)), InputError);
  EXPECT_THROW(ExtractSubmesh(sphere, std::vector<char>(3, 1)), InputError);
}

TEST(Submesh, RestrictMapKeepsThePartsRows) {
  const TriangleMesh sphere = MakeIcosphere(2, 1.0);
  const Submesh cap = ExtractSubmesh(sphere, FacesWithinRadius(sphere, 5, 0.6));
  Eigen::VectorXi to(sphere.num_vertices());
  for (int v = 0; v < sphere.num_vertices(); ++v) to[v] = (v * 7) % sphere.num_vertices();
  const SurfaceMap whole = SurfaceMap::FromVertexMap(to, sphere.F());
  const SurfaceMap part = RestrictMap(whole, cap);
  ASSERT_EQ(part.size(), cap.mesh.num_vertices());
  for (int i = 0; i < part.size(); ++i) {
    EXPECT_EQ(part[i].face, whole[cap.original_vertex[i]].face);
    EXPECT_EQ(part[i].bary, whole[cap.original_vertex[i]].bary);
  }
}

}  // namespace
}  // namespace libmatch
