#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <tuple>

#include "libmatch/eval/exact_geodesics.h"
#include "libmatch/eval/geodesic_error.h"
#include "libmatch/eval/heat_geodesics.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

SurfacePoint RandomPoint(int num_faces, std::mt19937& rng) {
  std::uniform_int_distribution<int> face(0, num_faces - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SurfacePoint p;
  p.face = face(rng);
  double a = u(rng), b = u(rng);
  if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
  p.bary = Eigen::Vector3d(1.0 - a - b, a, b);
  return p;
}

double GreatCircle(const Eigen::RowVector3d& a, const Eigen::RowVector3d& b, double r) {
  return r * std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

TEST(ExactGeodesics, FlatGridGivesEuclideanDistance) {
  const TriangleMesh grid = MakeGrid(8, 6, 2.0, 1.5);
  std::mt19937 rng(3);
  ExactGeodesics geodesics(grid);
  for (int trial = 0; trial < 3; ++trial) {
    const SurfacePoint source = RandomPoint(grid.num_faces(), rng);
    std::vector<SurfacePoint> targets;
    for (int k = 0; k < 20; ++k) targets.push_back(RandomPoint(grid.num_faces(), rng));
    const Eigen::VectorXd d = geodesics.Distances(source, targets);
    const Eigen::RowVector3d s = source.Evaluate(grid.V(), grid.F());
    for (int k = 0; k < 20; ++k)
      EXPECT_NEAR(d(k), (targets[k].Evaluate(grid.V(), grid.F()) - s).norm(), 1e-9);
  }
}

TEST(ExactGeodesics, SphereWithinOnePercentOfGreatCircle) {
  const double r = 1.5;
  const TriangleMesh sphere = MakeIcosphere(3, r);  // 642 vertices
  ExactGeodesics geodesics(sphere);
  std::mt19937 rng(11);
  double worst = 0.0;
  for (int trial = 0; trial < 2; ++trial) {
    const SurfacePoint source = RandomPoint(sphere.num_faces(), rng);
    const Eigen::VectorXd d = geodesics.VertexDistances(source);
    const Eigen::RowVector3d s = source.Evaluate(sphere.V(), sphere.F());
    for (int v = 0; v < sphere.num_vertices(); ++v) {
      const double analytic = GreatCircle(s, sphere.V().row(v), r);
      if (analytic < 0.3 * r) continue;  // relative error is meaningless next to the source
      worst = std::max(worst, std::abs(d(v) - analytic) / analytic);
    }
  }
  std::printf("exact geodesics on icosphere(3): max relative deviation from great circle %.4f\n",
              worst);
  EXPECT_LT(worst, 0.01);
}

TEST(HeatGeodesics, SphereWithinMeasuredToleranceOfExactAndAnalytic) {
  const double r = 1.0;
  const TriangleMesh sphere = MakeIcosphere(3, r);
  HeatGeodesics heat(sphere);
  ExactGeodesics exact(sphere);
  double worst_analytic = 0.0, worst_exact = 0.0;
  for (const int source : {0, 17, 300}) {
    const Eigen::VectorXd h = heat.VertexDistances(source);
    const Eigen::VectorXd e = exact.Distances(
        SurfaceMap::FromVertexMap(Eigen::VectorXi::Constant(1, source), sphere.F())[0],
        SurfaceMap::FromVertexMap(
            Eigen::VectorXi::LinSpaced(sphere.num_vertices(), 0, sphere.num_vertices() - 1),
            sphere.F())
            .points());
    EXPECT_NEAR(h(source), 0.0, 1e-9);
    for (int v = 0; v < sphere.num_vertices(); ++v) {
      const double analytic = GreatCircle(sphere.V().row(source), sphere.V().row(v), r);
      worst_analytic = std::max(worst_analytic, std::abs(h(v) - analytic));
      worst_exact = std::max(worst_exact, std::abs(h(v) - e(v)));
    }
  }
  std::printf(
      "heat method on icosphere(3), radius 1: max |heat - great circle| %.4f, max |heat - exact| "
      "%.4f\n",
      worst_analytic, worst_exact);
  // Measured: ≈0.05 on this mesh (edge length ≈0.15); 0.1 leaves room without hiding a failure
  // (the sphere's half circumference is π).
  EXPECT_LT(worst_analytic, 0.1);
  EXPECT_LT(worst_exact, 0.1);
}

TEST(HeatGeodesics, FaceInteriorSourceUsesTheCornerRule) {
  const TriangleMesh grid = MakeGrid(10, 10);
  HeatGeodesics heat(grid);
  std::mt19937 rng(5);
  const SurfacePoint source = RandomPoint(grid.num_faces(), rng);
  std::vector<SurfacePoint> targets;
  for (int k = 0; k < 30; ++k) targets.push_back(RandomPoint(grid.num_faces(), rng));
  targets.push_back(source);
  const Eigen::VectorXd d = heat.Distances(source, targets);
  const Eigen::RowVector3d s = source.Evaluate(grid.V(), grid.F());
  double worst = 0.0;
  for (int k = 0; k < 30; ++k)
    worst = std::max(worst, std::abs(d(k) - (targets[k].Evaluate(grid.V(), grid.F()) - s).norm()));
  std::printf(
      "heat method, face-interior source on a 10x10 unit grid: max |heat - euclidean| %.4f\n",
      worst);
  EXPECT_LT(worst, 0.1);  // one edge length (0.1 … 0.14) bounds the corner rule's overestimate
  EXPECT_DOUBLE_EQ(d(30), 0.0);
}

TEST(PairedGeodesicDistances, ExactAndHeatAgreeOnAGridAndRefuseBadInput) {
  const TriangleMesh grid = MakeGrid(6, 6);
  std::mt19937 rng(9);
  std::vector<SurfacePoint> from, to;
  for (int k = 0; k < 12; ++k) {
    from.push_back(RandomPoint(grid.num_faces(), rng));
    to.push_back(SurfaceMap::FromVertexMap(Eigen::VectorXi::Constant(1, k % 5), grid.F())[0]);
  }
  const Eigen::VectorXd exact = PairedGeodesicDistances(grid, from, to, GeodesicMethod::kExact);
  const Eigen::VectorXd heat = PairedGeodesicDistances(grid, from, to, GeodesicMethod::kHeat);
  for (int k = 0; k < 12; ++k) {
    EXPECT_NEAR(exact(k),
                (from[k].Evaluate(grid.V(), grid.F()) - to[k].Evaluate(grid.V(), grid.F())).norm(),
                1e-9);
    // Heat is weakest at the boundary (all sources here are boundary vertices): measured ≤ 0.065
    // on this grid of edge length 1/6.
    EXPECT_NEAR(heat(k), exact(k), 0.1);
  }
  // Two workers give the same numbers as one.
  EXPECT_EQ(PairedGeodesicDistances(grid, from, to, GeodesicMethod::kExact, 2), exact);
  EXPECT_EQ(PairedGeodesicDistances(grid, from, to, GeodesicMethod::kHeat, 2), heat);
  to[3].face = grid.num_faces();
  EXPECT_THROW(PairedGeodesicDistances(grid, from, to, GeodesicMethod::kExact), InputError);
  EXPECT_THROW(ParseGeodesicMethod("dijkstra"), InputError);
}

// Every vertex of `mesh` mapped to one of its neighbours: errors of about one edge.
SurfaceMap NeighbourMap(const TriangleMesh& mesh) {
  Eigen::VectorXi neighbour(mesh.num_vertices());
  for (int e = 0; e < mesh.num_edges(); ++e) neighbour(mesh.edges()(e, 0)) = mesh.edges()(e, 1);
  for (int e = 0; e < mesh.num_edges(); ++e) neighbour(mesh.edges()(e, 1)) = mesh.edges()(e, 0);
  return SurfaceMap::FromVertexMap(neighbour, mesh.F());
}

TEST(GeodesicError, HeatWithLocalExactPatchesMatchesExactForSmallErrors) {
  // Map every vertex of a sphere to a neighbour: errors ≈ one edge (≈0.04 normalised), inside the
  // patch radius, so the reported heat-path errors must equal the exact ones.
  const TriangleMesh sphere = MakeIcosphere(3);
  const SurfaceMap P = NeighbourMap(sphere);
  // Every 8th vertex keeps the exact reference fast.
  const Eigen::VectorXi ids =
      Eigen::VectorXi::LinSpaced(sphere.num_vertices() / 8, 0, sphere.num_vertices() - 8);
  const GroundTruth gt = GroundTruthFromVertexPairs(ids, ids, sphere.F());
  GeodesicErrorOptions exact_options;
  exact_options.method = GeodesicMethod::kExact;
  GeodesicErrorOptions heat_options;
  heat_options.method = GeodesicMethod::kHeat;
  heat_options.deviation_samples = 0;
  heat_options.threads = 2;
  const GeodesicErrorResult exact = ComputeGeodesicError(sphere, P, gt, exact_options);
  const GeodesicErrorResult refined = ComputeGeodesicError(sphere, P, gt, heat_options);
  heat_options.local_exact_radius = 0.0;
  const GeodesicErrorResult raw = ComputeGeodesicError(sphere, P, gt, heat_options);
  EXPECT_EQ(refined.locally_exact_pairs, gt.size());
  EXPECT_EQ(raw.locally_exact_pairs, 0);
  EXPECT_LT((refined.errors - exact.errors).cwiseAbs().maxCoeff(), 1e-9);
  const double raw_deviation = (raw.errors - exact.errors).cwiseAbs().maxCoeff();
  std::printf(
      "neighbour map on icosphere(3): raw heat max deviation %.2e, with local exact patches %.2e\n",
      raw_deviation, (refined.errors - exact.errors).cwiseAbs().maxCoeff());
  EXPECT_GT(raw_deviation, 1e-4);
}

TEST(GeodesicError, LocalExactPatchesAreExactForGeodesicsMuchLongerThanTheirChord) {
  // Every vertex of a torus mapped to the opposite side of its tube: geodesic ≈ π r around the
  // tube, chord 2r, so the first, thin patch (1.25 × chord) cannot hold the geodesic and the
  // second round (sized by the first round's patch distance) must certify it.
  const TriangleMesh torus = MakeTorus(24, 12);
  Vertices opposite = torus.V();
  for (int i = 0; i < torus.num_vertices(); ++i) {
    Eigen::RowVector3d centre(torus.V()(i, 0), torus.V()(i, 1), 0.0);
    centre *= 1.0 / centre.norm();  // the tube's centre circle has radius 1
    opposite.row(i) = 2.0 * centre - torus.V().row(i);
  }
  const SurfaceMap P = ProjectOnce(opposite, torus.V(), torus.F());
  const Eigen::VectorXi ids =
      Eigen::VectorXi::LinSpaced(torus.num_vertices() / 6, 0, torus.num_vertices() - 6);
  const GroundTruth gt = GroundTruthFromVertexPairs(ids, ids, torus.F());
  GeodesicErrorOptions exact_options;
  exact_options.method = GeodesicMethod::kExact;
  GeodesicErrorOptions local_options;
  local_options.method = GeodesicMethod::kHeat;
  local_options.deviation_samples = 0;
  local_options.local_exact_radius = 0.5;  // normalised; the geodesics are ≈ 0.3
  const GeodesicErrorResult exact = ComputeGeodesicError(torus, P, gt, exact_options);
  const GeodesicErrorResult local = ComputeGeodesicError(torus, P, gt, local_options);
  EXPECT_GT(exact.stats.mean, 0.25);
  EXPECT_EQ(local.locally_exact_pairs, gt.size());
  EXPECT_LT((local.errors - exact.errors).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(GeodesicError, SeveralMapsInOnePassAgreeWithOneAtATime) {
  // A near map (errors ≈ one edge, certified on patches) and a rotated one (long errors, heat),
  // against a ground truth with a mirrored image, evaluated together and one at a time.
  const TriangleMesh sphere = MakeIcosphere(3);
  const SurfaceMap near = NeighbourMap(sphere);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const SurfaceMap rotated =
      ProjectOnce((sphere.V() * R.transpose()).eval(), sphere.V(), sphere.F());
  const Eigen::VectorXi ids =
      Eigen::VectorXi::LinSpaced(sphere.num_vertices() / 16, 0, sphere.num_vertices() - 16);
  const Eigen::VectorXi mirrored = ids.reverse();
  const GroundTruth gt = GroundTruthFromVertexPairs(ids, ids, sphere.F(), &mirrored);
  for (const GeodesicMethod method : {GeodesicMethod::kExact, GeodesicMethod::kHeat}) {
    GeodesicErrorOptions options;
    options.method = method;
    options.deviation_samples = 0;
    options.local_exact_radius = 0.1;
    const std::vector<GeodesicErrorResult> both =
        ComputeGeodesicErrors(sphere, {&near, &rotated}, gt, options);
    ASSERT_EQ(both.size(), 2u);
    GeodesicErrorOptions exact_options = options;
    exact_options.method = GeodesicMethod::kExact;
    const SurfaceMap* maps[2] = {&near, &rotated};
    for (int m = 0; m < 2; ++m) {
      const GeodesicErrorResult alone = ComputeGeodesicError(sphere, *maps[m], gt, options);
      const GeodesicErrorResult exact = ComputeGeodesicError(sphere, *maps[m], gt, exact_options);
      ASSERT_EQ(both[m].errors.size(), gt.size());
      ASSERT_EQ(both[m].symmetric_errors.size(), gt.size());
      EXPECT_EQ(both[m].method_used, method);
      // Each value is the one-at-a-time value or, certified on a larger patch, the exact one.
      for (int k = 0; k < gt.size(); ++k) {
        for (const auto& [joint, single, truth] :
             {std::tuple{both[m].errors(k), alone.errors(k), exact.errors(k)},
              std::tuple{both[m].symmetric_errors(k), alone.symmetric_errors(k),
                         exact.symmetric_errors(k)}}) {
          EXPECT_TRUE(std::abs(joint - single) < 1e-9 || std::abs(joint - truth) < 1e-9)
              << "map " << m << " pair " << k << ": " << joint << " vs " << single << " / "
              << truth;
        }
      }
      EXPECT_GE(both[m].locally_exact_pairs, alone.locally_exact_pairs);
      if (method == GeodesicMethod::kExact) {
        EXPECT_LT((both[m].errors - exact.errors).cwiseAbs().maxCoeff(), 1e-12);
      }
    }
    EXPECT_LT(both[0].stats.mean, 0.5 * both[1].stats.mean);  // the maps stay apart (0.27×)
  }
}

}  // namespace
}  // namespace libmatch
