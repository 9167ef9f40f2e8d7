#include "libmatch/eval/region_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "libmatch/eval/map_evaluation.h"
#include "libmatch/mesh/edge_path_distances.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

TEST(FarthestPointRegions, SamplesAreDistinctAndEveryVertexGoesToItsNearestSample) {
  const TriangleMesh sphere = MakeIcosphere(3);
  const SourceRegions r = FarthestPointRegions(sphere, 12);
  ASSERT_EQ(r.samples.size(), 12u);
  EXPECT_EQ(std::set<int>(r.samples.begin(), r.samples.end()).size(), 12u);
  const Eigen::VectorXd from0 = EdgePathDistances(sphere.V(), sphere.F(), {0}).col(0);
  EXPECT_DOUBLE_EQ(from0(r.samples[0]), from0.maxCoeff()) << "first sample: farthest from 0";
  const Eigen::MatrixXd D = EdgePathDistances(sphere.V(), sphere.F(), r.samples);
  for (int v = 0; v < sphere.num_vertices(); ++v) {
    ASSERT_GE(r.region(v), 0);
    EXPECT_DOUBLE_EQ(D(v, r.region(v)), D.row(v).minCoeff()) << "vertex " << v;
  }
  // Farthest-point cells are of comparable size: none holds more than 3× its share.
  Eigen::VectorXi sizes = Eigen::VectorXi::Zero(12);
  for (int v = 0; v < sphere.num_vertices(); ++v) ++sizes(r.region(v));
  EXPECT_GT(sizes.minCoeff(), 0);
  EXPECT_LT(sizes.maxCoeff(), 3 * sphere.num_vertices() / 12);
  const SourceRegions again = FarthestPointRegions(sphere, 12);
  EXPECT_EQ(again.samples, r.samples);
  EXPECT_EQ(again.region, r.region);
}

TEST(FarthestPointRegions, ClampsToTheVertexCountAndRefusesNoRegions) {
  const TriangleMesh grid = MakeGrid(1, 1);  // 4 vertices
  const SourceRegions r = FarthestPointRegions(grid, 20);
  EXPECT_EQ(r.samples.size(), 4u);
  for (int v = 0; v < 4; ++v) EXPECT_EQ(r.samples[r.region(v)], v);
  EXPECT_THROW(FarthestPointRegions(grid, 0), InputError);
}

TEST(FarthestPointRegions, AnUnreachedComponentIsLeftOut) {
  const TriangleMesh a = MakeIcosphere(1);
  Vertices V(2 * a.num_vertices(), 3);
  V << a.V(), a.V().rowwise() + Eigen::RowVector3d(5, 0, 0);
  Faces F(2 * a.num_faces(), 3);
  F << a.F(), a.F().array() + a.num_vertices();
  const TriangleMesh two(V, F);
  const SourceRegions one = FarthestPointRegions(two, 1);
  EXPECT_EQ((one.region.array() < 0).count(), a.num_vertices());
  const SourceRegions both = FarthestPointRegions(two, 2);
  EXPECT_EQ((both.region.array() < 0).count(), 0) << "the second sample is in the other sphere";
  const Eigen::VectorXi ids = Eigen::VectorXi::LinSpaced(V.rows(), 0, V.rows() - 1);
  const RegionErrors e = SummarizeRegionErrors(one, ids, Eigen::VectorXd::Ones(V.rows()));
  EXPECT_EQ(e.counts.sum(), a.num_vertices());
  EXPECT_EQ(e.measured_regions, 1);
}

// A part mapped to the wrong place stands out per region; the same amount of error spread thinly
// over the whole surface does not, though its worst 10 % look the same.
TEST(SummarizeRegionErrors, TellsAWrongPartFromAScatteredTail) {
  const TriangleMesh sphere = MakeIcosphere(3);
  const int n = sphere.num_vertices();
  const SourceRegions regions = FarthestPointRegions(sphere, 10);
  const Eigen::VectorXi ids = Eigen::VectorXi::LinSpaced(n, 0, n - 1);
  Eigen::VectorXd part = Eigen::VectorXd::Constant(n, 0.01);
  for (int v = 0; v < n; ++v)
    if (regions.region(v) == 3) part(v) = 0.5;
  const RegionErrors wrong = SummarizeRegionErrors(regions, ids, part);
  EXPECT_EQ(wrong.worst_region, 3);
  EXPECT_DOUBLE_EQ(wrong.worst_region_mean, 0.5);
  EXPECT_DOUBLE_EQ(wrong.median, 0.01);
  EXPECT_DOUBLE_EQ(wrong.worst_region_ratio, 50.0);
  EXPECT_EQ(wrong.measured_regions, 10);
  EXPECT_EQ(wrong.counts.sum(), n);

  Eigen::VectorXd scattered = Eigen::VectorXd::Constant(n, 0.01);
  for (int v = 0; v < n; v += 10) scattered(v) = 0.5;  // every 10th vertex
  const RegionErrors tail = SummarizeRegionErrors(regions, ids, scattered);
  EXPECT_NEAR(tail.worst_decile_mean, 0.5, 0.01);
  EXPECT_GT(tail.worst_decile_mean / tail.median, 40.0);
  EXPECT_LT(tail.worst_region_ratio, 0.3 * wrong.worst_region_ratio);
  // Each region's mean is the mean of its own samples.
  for (int g = 0; g < 10; ++g) {
    double sum = 0.0;
    int count = 0;
    for (int v = 0; v < n; ++v)
      if (regions.region(v) == g) sum += scattered(v), ++count;
    EXPECT_EQ(tail.counts(g), count);
    EXPECT_NEAR(tail.means(g), sum / count, 1e-15);
  }
}

TEST(SummarizeRegionErrors, ZeroMedianAndBadInput) {
  const TriangleMesh grid = MakeGrid(2, 2);
  const SourceRegions regions = FarthestPointRegions(grid, 3);
  const Eigen::VectorXi ids = Eigen::VectorXi::LinSpaced(9, 0, 8);
  EXPECT_EQ(SummarizeRegionErrors(regions, ids, Eigen::VectorXd::Zero(9)).worst_region_ratio, 1.0);
  Eigen::VectorXd one_bad = Eigen::VectorXd::Zero(9);
  one_bad(4) = 1.0;
  EXPECT_TRUE(std::isinf(SummarizeRegionErrors(regions, ids, one_bad).worst_region_ratio));
  EXPECT_THROW(SummarizeRegionErrors(regions, ids.head(3), one_bad), InputError);
  Eigen::VectorXi outside = ids;
  outside(0) = 9;
  EXPECT_THROW(SummarizeRegionErrors(regions, outside, one_bad), InputError);
  one_bad(2) = std::nan("");
  EXPECT_THROW(SummarizeRegionErrors(regions, ids, one_bad), InputError);
  one_bad(2) = -1.0;
  EXPECT_THROW(SummarizeRegionErrors(regions, ids, one_bad), InputError);
}

TEST(EvaluateMap, ReportsRegionErrorsWithGroundTruth) {
  const TriangleMesh sphere = MakeIcosphere(2);
  const int n = sphere.num_vertices();
  const Eigen::VectorXi ids = Eigen::VectorXi::LinSpaced(n, 0, n - 1);
  // Vertex v ↦ the vertex nearest to its antipode: every pair is wrong by half the sphere.
  Eigen::VectorXi antipode(n);
  for (int v = 0; v < n; ++v)
    (sphere.V().rowwise() + sphere.V().row(v)).rowwise().squaredNorm().minCoeff(&antipode(v));
  const SurfaceMap P = SurfaceMap::FromVertexMap(antipode, sphere.F());
  const GroundTruth gt = GroundTruthFromVertexMap(ids, sphere.F());
  EvaluationOptions options;
  options.geodesic.method = GeodesicMethod::kExact;
  options.num_regions = 6;
  const MapEvaluation e = EvaluateMap(sphere, sphere, P, &gt, nullptr, options);
  ASSERT_TRUE(e.regions.has_value());
  EXPECT_EQ(e.regions->samples.size(), 6u);
  EXPECT_EQ(e.regions->counts.sum(), n);
  EXPECT_NEAR(e.regions->median, e.geodesic->stats.median, 1e-15);
  EXPECT_NEAR(e.regions->worst_region_ratio, 1.0, 0.05) << "uniformly wrong";
  EXPECT_NE(EvaluationSummaryJson(e).find("\"region_error\": {\"regions\": 6"), std::string::npos);
  options.num_regions = 0;
  EXPECT_FALSE(EvaluateMap(sphere, sphere, P, &gt, nullptr, options).regions.has_value());
  EXPECT_FALSE(EvaluateMap(sphere, sphere, P, nullptr, nullptr).regions.has_value());
}

}  // namespace
}  // namespace libmatch
