#include "libmatch/mesh/subdivision.h"

#include <gtest/gtest.h>

#include "libmatch/mesh/generators.h"

namespace libmatch {
namespace {

TEST(MidpointSubdivide, KeepsVerticesSurfaceAndTopology) {
  for (const TriangleMesh& mesh : {MakeIcosphere(1), MakeGrid(5, 4), MakeTorus(8, 5)}) {
    const TriangleMesh fine = MidpointSubdivide(mesh);
    ASSERT_EQ(fine.num_vertices(), mesh.num_vertices() + mesh.num_edges());
    ASSERT_EQ(fine.num_faces(), 4 * mesh.num_faces());
    EXPECT_EQ(fine.V().topRows(mesh.num_vertices()), mesh.V());  // original ids kept
    EXPECT_EQ(fine.genus(), mesh.genus());
    EXPECT_EQ(fine.boundary_loops().size(), mesh.boundary_loops().size());
    // Same surface: each coarse face splits into four faces of a quarter of its area, same normal.
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(fine.face_areas()(4 * f + k), mesh.face_areas()(f) / 4, 1e-12);
        EXPECT_GT(fine.face_normals().row(4 * f + k).dot(mesh.face_normals().row(f)), 1 - 1e-9);
      }
    // Every new vertex is the midpoint of the edge it is numbered after.
    for (int e = 0; e < mesh.num_edges(); ++e)
      EXPECT_LT((fine.V().row(mesh.num_vertices() + e) -
                 0.5 * (mesh.V().row(mesh.edges()(e, 0)) + mesh.V().row(mesh.edges()(e, 1))))
                    .norm(),
                1e-15);
  }
}

}  // namespace
}  // namespace libmatch
