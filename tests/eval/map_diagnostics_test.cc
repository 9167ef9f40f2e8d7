#include "libmatch/eval/map_diagnostics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "libmatch/eval/map_evaluation.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

Eigen::VectorXi IdentityIds(int n) { return Eigen::VectorXi::LinSpaced(n, 0, n - 1); }

// Vertex v of `mesh` ↦ the vertex nearest to its mirror image through the plane x = 0.
Eigen::VectorXi MirrorIds(const TriangleMesh& mesh) {
  Eigen::VectorXi m(mesh.num_vertices());
  for (int v = 0; v < m.size(); ++v) {
    const Eigen::RowVector3d q(-mesh.V()(v, 0), mesh.V()(v, 1), mesh.V()(v, 2));
    (mesh.V().rowwise() - q).rowwise().squaredNorm().minCoeff(&m(v));
  }
  return m;
}

TEST(MapDiagnostics, IdentityOfASphereIsPerfect) {
  const TriangleMesh sphere = MakeIcosphere(2);
  const SurfaceMap P = SurfaceMap::FromVertexMap(IdentityIds(sphere.num_vertices()), sphere.F());
  const MapDiagnostics d = ComputeMapDiagnostics(sphere, sphere, P);
  EXPECT_LT(d.curvature_error, 1e-12);
  EXPECT_EQ(d.flipped_triangles, 0);
  EXPECT_EQ(d.degenerate_triangles, 0);
  EXPECT_LT(d.area_distortion_mean, 1e-12);
}

TEST(MapDiagnostics, AMirrorFlipsEveryTriangle) {
  // The icosphere is symmetric under x ↦ −x, so the mirror is a vertex map that reverses the
  // orientation of every triangle while keeping areas and curvature.
  const TriangleMesh sphere = MakeIcosphere(2);
  const SurfaceMap mirror = SurfaceMap::FromVertexMap(MirrorIds(sphere), sphere.F());
  const MapDiagnostics d = ComputeMapDiagnostics(sphere, sphere, mirror);
  EXPECT_EQ(d.flipped_triangles, sphere.num_faces());
  EXPECT_LT(d.area_distortion_mean, 1e-9);
  EXPECT_LT(d.curvature_error, 1e-9);
}

TEST(MapDiagnostics, AgreesWithTheFullEvaluationOnADistortedMap) {
  // Sphere → torus by nearest vertex after scaling: curvature mismatch, area distortion and some
  // inverted triangles; the cached evaluator must give EvaluateMap's numbers.
  const TriangleMesh source = MakeIcosphere(3, 1.3);
  const TriangleMesh target = MakeTorus(24, 12);
  Eigen::VectorXi nearest(source.num_vertices());
  for (int v = 0; v < source.num_vertices(); ++v)
    (target.V().rowwise() - source.V().row(v)).rowwise().squaredNorm().minCoeff(&nearest(v));
  const SurfaceMap P = SurfaceMap::FromVertexMap(nearest, target.F());
  const MapEvaluation full = EvaluateMap(source, target, P, nullptr, nullptr, EvaluationOptions());
  const MapDiagnosticsEvaluator evaluator(source, target);
  for (int repeat = 0; repeat < 2; ++repeat) {  // the cache gives the same answer every time
    const MapDiagnostics d = evaluator.Evaluate(P);
    EXPECT_GT(d.curvature_error, 0.1);
    EXPECT_NEAR(d.curvature_error, full.mean_curvature_error, 1e-12 * full.mean_curvature_error);
    EXPECT_EQ(d.flipped_triangles, full.flipped_triangles);
    EXPECT_EQ(d.degenerate_triangles, full.degenerate_triangles);
    EXPECT_GT(d.area_distortion_mean, 0.01);
    EXPECT_NEAR(d.area_distortion_mean, full.area.mean, 1e-12 * full.area.mean);
  }
}

TEST(MapDiagnostics, ARowCountMismatchIsRefused) {
  const TriangleMesh sphere = MakeIcosphere(1);
  const SurfaceMap P = SurfaceMap::FromVertexMap(IdentityIds(5), sphere.F());
  EXPECT_THROW(ComputeMapDiagnostics(sphere, sphere, P), InputError);
}

}  // namespace
}  // namespace libmatch
