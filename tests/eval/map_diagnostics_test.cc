#include "libmatch/eval/map_diagnostics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "libmatch/eval/distortion.h"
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
  const OrientationCheck orientation = CheckOrientation(source, target, P);
  const MapDiagnosticsEvaluator evaluator(source, target);
  for (int repeat = 0; repeat < 2; ++repeat) {  // the cache gives the same answer every time
    const MapDiagnostics d = evaluator.Evaluate(P);
    EXPECT_GT(d.curvature_error, 0.1);
    EXPECT_NEAR(d.curvature_error, full.mean_curvature_error, 1e-12 * full.mean_curvature_error);
    EXPECT_EQ(d.flipped_triangles, full.flipped_triangles);
    EXPECT_EQ(d.degenerate_triangles, full.degenerate_triangles);
    EXPECT_EQ(d.flipped_large_triangles, full.flipped_large_triangles);
    EXPECT_EQ(d.flipped_large_triangles, orientation.num_flipped_large);
    EXPECT_GT(d.area_distortion_mean, 0.01);
    EXPECT_NEAR(d.area_distortion_mean, full.area.mean, 1e-12 * full.area.mean);
  }
}

// Source vertex v ↦ near the target vertex nearest to positions.row(v): moved into one of that
// vertex's faces by pseudo-random barycentric weights up to 0.25 on the other two corners. The
// triangles a vertex map would collapse become small and of either orientation, so the map has
// flipped slivers as well as large flips.
SurfaceMap JitteredNearestVertexMap(const Vertices& positions, const TriangleMesh& target) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> weight(0.0, 0.25);
  std::vector<SurfacePoint> points(positions.rows());
  for (int v = 0; v < positions.rows(); ++v) {
    int nearest = 0;
    (target.V().rowwise() - positions.row(v)).rowwise().squaredNorm().minCoeff(&nearest);
    int face = 0, corner = 0;
    for (int f = 0; f < target.num_faces(); ++f)
      for (int k = 0; k < 3; ++k)
        if (target.F()(f, k) == nearest) face = f, corner = k;
    const double u = weight(rng), w = weight(rng);
    points[v].face = face;
    points[v].bary(corner) = 1.0 - u - w;
    points[v].bary((corner + 1) % 3) = u;
    points[v].bary((corner + 2) % 3) = w;
  }
  return SurfaceMap(points);
}

TEST(MapDiagnostics, CountsTheLargeFlipsAsCheckOrientationAndEvaluateMap) {
  const TriangleMesh source = MakeIcosphere(3, 1.3);
  const TriangleMesh target = MakeTorus(24, 12);
  const SurfaceMap P = JitteredNearestVertexMap(source.V(), target);
  const OrientationCheck orientation = CheckOrientation(source, target, P);
  // Both kinds of flip occur, so the split is tested, not only the sum.
  ASSERT_GT(orientation.num_flipped_large, 0);
  ASSERT_LT(orientation.num_flipped_large, orientation.num_flipped);
  const MapDiagnostics d = ComputeMapDiagnostics(source, target, P);
  EXPECT_EQ(d.flipped_triangles, orientation.num_flipped);
  EXPECT_EQ(d.flipped_large_triangles, orientation.num_flipped_large);
  const MapEvaluation full = EvaluateMap(source, target, P, nullptr, nullptr);
  EXPECT_EQ(full.flipped_large_triangles, orientation.num_flipped_large);
}

TEST(MapDiagnostics, CommonScaleCountsLargeFlipsInTheTargetsUnits) {
  // The sphere at 4× the torus's area: in common units every mapped triangle is 4× smaller
  // relative to its rest area than at unit area, so fewer flips are large, as in EvaluateMap's
  // partial mode.
  const TriangleMesh target = MakeTorus(24, 12);
  const TriangleMesh unit = MakeIcosphere(3, 1.3);
  const TriangleMesh source =
      unit.WithVertices(unit.V() * std::sqrt(4.0 * target.total_area() / unit.total_area()));
  const SurfaceMap P = JitteredNearestVertexMap(unit.V(), target);
  EvaluationOptions partial;
  partial.partial = true;
  const MapEvaluation full = EvaluateMap(source, target, P, nullptr, nullptr, partial);
  const MapDiagnostics common = ComputeMapDiagnostics(source, target, P, true);
  const MapDiagnostics each = ComputeMapDiagnostics(source, target, P, false);
  EXPECT_EQ(common.flipped_large_triangles, full.flipped_large_triangles);
  EXPECT_EQ(common.flipped_triangles, each.flipped_triangles);
  EXPECT_LT(common.flipped_large_triangles, each.flipped_large_triangles);
  EXPECT_GT(common.flipped_large_triangles, 0);
}

TEST(MapDiagnostics, ARowCountMismatchIsRefused) {
  const TriangleMesh sphere = MakeIcosphere(1);
  const SurfaceMap P = SurfaceMap::FromVertexMap(IdentityIds(5), sphere.F());
  EXPECT_THROW(ComputeMapDiagnostics(sphere, sphere, P), InputError);
}

}  // namespace
}  // namespace libmatch
