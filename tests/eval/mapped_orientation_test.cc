#include "libmatch/eval/mapped_orientation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <utility>
#include <vector>

#include "libmatch/eval/distortion.h"
#include "libmatch/mesh/generators.h"

namespace libmatch {
namespace {

// A random map of `mesh` onto itself that keeps most images near their vertex: each vertex goes,
// on a random face around it (now and then any face), to its own corner, onto an edge or inside.
// Triangles then map into one face or across edges (no common face); a few collapse to a point.
SurfaceMap RandomLocalMap(const TriangleMesh& mesh, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Faces& F = mesh.F();
  std::vector<std::vector<std::pair<int, int>>> corners(mesh.num_vertices());  // (face, k)
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) corners[F(f, k)].push_back({f, k});
  SurfaceMap P(std::vector<SurfacePoint>(mesh.num_vertices()));
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const auto& around = corners[v];
    auto [face, k] = around[std::uniform_int_distribution<int>(0, around.size() - 1)(rng)];
    if (unit(rng) < 0.1) face = std::uniform_int_distribution<int>(0, F.rows() - 1)(rng);
    SurfacePoint p;
    p.face = face;
    const double kind = unit(rng);
    if (kind < 0.4) {  // on a target vertex
      p.bary = Eigen::Vector3d::Zero();
      p.bary(k) = 1.0;
    } else if (kind < 0.7) {  // on an edge of the face
      const double t = unit(rng);
      p.bary = Eigen::Vector3d::Zero();
      p.bary(k) = t;
      p.bary((k + 1 + (unit(rng) < 0.5)) % 3) = 1.0 - t;
    } else {
      const Eigen::Vector3d b(unit(rng) + 0.01, unit(rng) + 0.01, unit(rng) + 0.01);
      p.bary = b / b.sum();
    }
    P[v] = p;
  }
  for (int i = 0; i < 5; ++i) {  // a few triangles collapsed to a point: degenerate
    const int f = std::uniform_int_distribution<int>(0, F.rows() - 1)(rng);
    P[F(f, 1)] = P[F(f, 0)];
    P[F(f, 2)] = P[F(f, 0)];
  }
  return P;
}

// The definition (mapped_orientation.h) computed directly: face lists by scanning every target
// face, normals from cross products.
struct BruteForce {
  Eigen::Vector3d reference;
  int state;  // 0 ok, 1 degenerate, 2 flipped
};

BruteForce BruteForceOrientation(const TriangleMesh& source, const TriangleMesh& target,
                                 const SurfaceMap& P, int f, double degenerate_ratio) {
  const Faces& TF = target.F();
  const Vertices& TV = target.V();
  auto face_cross = [&](int g) {
    const Eigen::Vector3d a = TV.row(TF(g, 0)).transpose(), b = TV.row(TF(g, 1)).transpose(),
                          c = TV.row(TF(g, 2)).transpose();
    return Eigen::Vector3d((b - a).cross(c - a));
  };
  auto faces_of = [&](const SurfacePoint& p) {
    for (int k = 0; k < 3; ++k)
      if (p.bary(k) >= 1.0 - 1e-9) {
        std::vector<int> faces;
        for (int g = 0; g < TF.rows(); ++g)
          if (TF(g, 0) == TF(p.face, k) || TF(g, 1) == TF(p.face, k) || TF(g, 2) == TF(p.face, k))
            faces.push_back(g);
        return faces;
      }
    return std::vector<int>{p.face};
  };
  auto holds = [](const std::vector<int>& list, int g) {
    for (int h : list)
      if (h == g) return true;
    return false;
  };
  const SurfacePoint& p0 = P[source.F()(f, 0)];
  const SurfacePoint& p1 = P[source.F()(f, 1)];
  const SurfacePoint& p2 = P[source.F()(f, 2)];
  const std::vector<int> l0 = faces_of(p0), l1 = faces_of(p1), l2 = faces_of(p2);
  BruteForce out;
  out.reference = Eigen::Vector3d::Zero();
  bool found = false;
  for (int g : l0)
    if (!found && holds(l1, g) && holds(l2, g)) {
      out.reference = face_cross(g).normalized();
      found = true;
    }
  if (!found) {
    for (const SurfacePoint* p : {&p0, &p1, &p2})
      for (int j = 0; j < 3; ++j) {
        Eigen::Vector3d vertex_normal = Eigen::Vector3d::Zero();  // area-weighted
        for (int g = 0; g < TF.rows(); ++g)
          if (TF(g, 0) == TF(p->face, j) || TF(g, 1) == TF(p->face, j) ||
              TF(g, 2) == TF(p->face, j))
            vertex_normal += face_cross(g);
        out.reference += p->bary(j) * vertex_normal.normalized();
      }
    if (out.reference.norm() > 0.0) out.reference.normalize();
  }
  const Vertices Y = P.Apply(TV, TF);
  const Eigen::Vector3d y0 = Y.row(source.F()(f, 0)).transpose(),
                        y1 = Y.row(source.F()(f, 1)).transpose(),
                        y2 = Y.row(source.F()(f, 2)).transpose();
  const Eigen::Vector3d n = (y1 - y0).cross(y2 - y0);
  const Vertices& SV = source.V();
  const double rest = 0.5 * (SV.row(source.F()(f, 1)) - SV.row(source.F()(f, 0)))
                                .cross(SV.row(source.F()(f, 2)) - SV.row(source.F()(f, 0)))
                                .norm();
  if (!(0.5 * n.norm() > degenerate_ratio * rest))
    out.state = 1;
  else
    out.state = n.dot(out.reference) < 0.0 ? 2 : 0;
  return out;
}

TEST(MappedTriangleOrientation, MatchesABruteForceComputationOnRandomMaps) {
  const TriangleMesh mesh = MakeIcosphere(2);
  int counts[3] = {0, 0, 0}, common_face = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const SurfaceMap P = RandomLocalMap(mesh, seed);
    const Vertices images = P.Apply(mesh.V(), mesh.F());
    const MappedTriangleOrientation orientation(mesh, mesh);
    for (int f = 0; f < mesh.num_faces(); ++f) {
      const BruteForce expected = BruteForceOrientation(mesh, mesh, P, f, 1e-12);
      const Eigen::Vector3d reference = orientation.ReferenceNormal(f, P);
      ASSERT_LT((reference - expected.reference).norm(), 1e-12) << "seed " << seed << " face " << f;
      double area = -1.0;
      const int state = orientation.Of(f, P, images, &area);
      ASSERT_EQ(state, expected.state) << "seed " << seed << " face " << f;
      EXPECT_GE(area, 0.0);
      ++counts[state];
      for (int g = 0; g < mesh.num_faces(); ++g)
        if ((reference - mesh.face_normals().row(g).transpose()).norm() < 1e-15) {
          ++common_face;
          break;
        }
    }
  }
  // The maps exercise every state and both kinds of reference normal.
  EXPECT_GT(counts[0], 0);
  EXPECT_GT(counts[1], 0);
  EXPECT_GT(counts[2], 0);
  EXPECT_GT(common_face, 0);
  EXPECT_LT(common_face, 5 * mesh.num_faces());
}

// The per-triangle class and the all-triangles functions agree exactly, triangle by triangle.
TEST(MappedTriangleOrientation, AgreesWithCheckOrientationOnEveryTriangle) {
  const TriangleMesh source = MakeIcosphere(2);
  Vertices V = source.V();
  V.col(2) *= 0.6;  // a target of other normals, same connectivity
  const TriangleMesh target(V, source.F());
  for (unsigned seed = 11; seed <= 13; ++seed) {
    const SurfaceMap P = RandomLocalMap(target, seed);
    for (double ratio : {1e-12, 0.05}) {
      const MappedTriangleOrientation orientation(source, target, ratio);
      const Vertices images = P.Apply(target.V(), target.F());
      const OrientationCheck check = CheckOrientation(source, target, P, ratio);
      const Eigen::MatrixX3d normals = MappedTriangleNormals(source, target, P);
      int flipped = 0, degenerate = 0;
      for (int f = 0; f < source.num_faces(); ++f) {
        const MappedTriangleOrientation::State state = orientation.Of(f, P, images);
        ASSERT_EQ(check.flipped(f), state == MappedTriangleOrientation::kFlipped) << f;
        ASSERT_EQ(check.degenerate(f), state == MappedTriangleOrientation::kDegenerate) << f;
        const Eigen::Vector3d reference = orientation.ReferenceNormal(f, P);
        ASSERT_TRUE((normals.row(f).transpose().array() == reference.array()).all()) << f;
        flipped += state == MappedTriangleOrientation::kFlipped;
        degenerate += state == MappedTriangleOrientation::kDegenerate;
      }
      EXPECT_EQ(check.num_flipped, flipped);
      EXPECT_EQ(check.num_degenerate, degenerate);
      EXPECT_GT(flipped, 0);
      EXPECT_GT(degenerate, 0);
    }
  }
}

}  // namespace
}  // namespace libmatch
