#include "libmatch/mesh/triangle_mesh.h"

#include <gtest/gtest.h>

#include <random>

#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

TEST(TriangleMesh, IcosphereTopology) {
  const TriangleMesh m = MakeIcosphere(2);
  EXPECT_EQ(m.num_vertices(), 162);
  EXPECT_EQ(m.num_faces(), 320);
  EXPECT_EQ(m.num_edges(), 480);
  EXPECT_EQ(m.euler_characteristic(), 2);
  EXPECT_EQ(m.genus(), 0);
  EXPECT_EQ(m.num_components(), 1);
  EXPECT_TRUE(m.boundary_loops().empty());
  EXPECT_EQ(static_cast<int>(m.hinges().size()), m.num_edges());
}

TEST(TriangleMesh, TorusTopology) {
  const TriangleMesh m = MakeTorus(12, 8);
  EXPECT_EQ(m.euler_characteristic(), 0);
  EXPECT_EQ(m.genus(), 1);
  EXPECT_TRUE(m.boundary_loops().empty());
}

TEST(TriangleMesh, GridTopologyAndBoundary) {
  const TriangleMesh m = MakeGrid(5, 4, 2.0, 1.0);
  EXPECT_EQ(m.num_vertices(), 30);
  EXPECT_EQ(m.num_faces(), 40);
  EXPECT_EQ(m.euler_characteristic(), 1);
  ASSERT_EQ(m.boundary_loops().size(), 1u);
  EXPECT_EQ(m.boundary_loops()[0].size(), 18u);
  EXPECT_EQ(m.boundary_edges().rows(), 18);
  EXPECT_EQ(m.genus(), 0);
  EXPECT_NEAR(m.total_area(), 2.0, 1e-14);
}

TEST(TriangleMesh, MeanEdgeLength) {
  // One right triangle with legs 3 and 4: edges 3, 4, 5.
  Vertices V(3, 3);
  V << 0, 0, 0, 3, 0, 0, 0, 4, 0;
  Faces F(1, 3);
  F << 0, 1, 2;
  EXPECT_NEAR(TriangleMesh(V, F).mean_edge_length(), 4.0, 1e-15);
  EXPECT_EQ(TriangleMesh().mean_edge_length(), 0.0);
}

TEST(TriangleMesh, HingesAreConsistentlyOriented) {
  const TriangleMesh m = MakeIcosphere(1);
  for (const Hinge& h : m.hinges()) {
    // face0 contains v0 -> v1 -> opp0 cyclically, face1 contains v1 -> v0 -> opp1.
    auto cyclic = [&](int f, int a, int b, int c) {
      for (int k = 0; k < 3; ++k)
        if (m.F()(f, k) == a && m.F()(f, (k + 1) % 3) == b && m.F()(f, (k + 2) % 3) == c)
          return true;
      return false;
    };
    EXPECT_TRUE(cyclic(h.face0, h.v0, h.v1, h.opp0));
    EXPECT_TRUE(cyclic(h.face1, h.v1, h.v0, h.opp1));
  }
}

TEST(TriangleMesh, MassSumsToArea) {
  for (const TriangleMesh& m : {MakeIcosphere(3), MakeTorus(20, 10), MakeGrid(7, 3)}) {
    EXPECT_NEAR(m.vertex_mass().sum(), m.total_area(), 1e-12 * m.total_area());
    EXPECT_NEAR(m.face_areas().sum(), m.total_area(), 1e-12 * m.total_area());
    EXPECT_GT(m.vertex_mass().minCoeff(), 0.0);
  }
}

TEST(TriangleMesh, OutwardNormalsOnSphere) {
  const TriangleMesh m = MakeIcosphere(2);
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::RowVector3d c =
        (m.V().row(m.F()(f, 0)) + m.V().row(m.F()(f, 1)) + m.V().row(m.F()(f, 2))) / 3.0;
    EXPECT_GT(m.face_normals().row(f).dot(c), 0.0);
    EXPECT_NEAR(m.face_normals().row(f).norm(), 1.0, 1e-12);
  }
}

TEST(TriangleMesh, UnitAreaNormalisationRoundTrip) {
  std::mt19937 rng(3);
  const TriangleMesh m = MakeTorus(16, 9, 3.0, 1.0);
  const Vertices moved = testing::RandomRigidMotion(m.V(), rng) * 7.0;
  const TriangleMesh input = m.WithVertices(moved);
  const Similarity s = UnitAreaSimilarity(input);
  const TriangleMesh unit = input.WithVertices(s.Apply(input.V()));
  EXPECT_NEAR(unit.total_area(), 1.0, 1e-12);
  // Area-weighted centroid at the origin.
  Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
  for (int f = 0; f < unit.num_faces(); ++f)
    c += unit.face_areas()(f) *
         (unit.V().row(unit.F()(f, 0)) + unit.V().row(unit.F()(f, 1)) +
          unit.V().row(unit.F()(f, 2))) /
         3.0;
  EXPECT_LT(c.norm(), 1e-12);
  EXPECT_LT((s.Inverse(unit.V()) - input.V()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TriangleMesh, RejectsNonManifoldEdge) {
  Vertices V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1;
  Faces F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(TriangleMesh(V, F), InputError);
}

}  // namespace
}  // namespace libmatch
