#include "libmatch/init/hot_zoomout.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "init_test_meshes.h"
#include "libmatch/eval/distortion.h"
#include "libmatch/init/functional_map_conversion.h"
#include "libmatch/init/initial_maps.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

using testing::MatchingPair;

// A spectral basis small enough for a test (ZoomOut 10 → 40 as in the other init tests).
SpectralInitOptions SmallZoomOut() {
  SpectralInitOptions o;
  o.num_eigs_fmap = 20;
  o.zoomout_start = 10;
  o.zoomout_end = 40;
  return o;
}

double LandmarkMiss(const SurfaceMap& map, const TriangleMesh& target, int s, int t) {
  return (map[s].Evaluate(target.V(), target.F()) - target.V().row(t)).norm();
}

// Valid maps both ways, landmarks near their partners (exactly with pins), not mirrored, and
// about as accurate as HOT on a smooth pair.
TEST(HotZoomOut, RefinesHotIntoValidLandmarkRespectingMaps) {
  const MatchingPair pair = testing::MakeEllipsoidPair(3, 4, 6, /*bumps=*/true);
  const InitialMaps hot = HotInitialMaps(pair.source, pair.target, pair.landmarks);
  const double hot_error = MeanEuclideanError(hot.forward, pair.target, pair.truth_forward);
  for (const auto& [pins, anchor] : {std::pair{false, 30.0}, {true, 30.0}, {false, 0.0}}) {
    SpectralInitOptions spectral = SmallZoomOut();
    spectral.pin_landmarks = pins;
    HotZoomOutOptions options;
    options.anchor_weight = anchor;
    const InitialMaps maps =
        HotZoomOutInitialMaps(pair.source, pair.target, pair.landmarks, {}, spectral, options);
    maps.forward.Check(pair.target.num_faces());
    maps.backward.Check(pair.source.num_faces());
    ASSERT_EQ(maps.forward.size(), pair.source.num_vertices());
    ASSERT_EQ(maps.backward.size(), pair.target.num_vertices());
    const double edge = pair.target.mean_edge_length();
    for (const auto& [s, t] : pair.landmarks.pairs) {
      const double forward = LandmarkMiss(maps.forward, pair.target, s, t);
      const double backward = LandmarkMiss(maps.backward, pair.source, t, s);
      if (pins) {
        EXPECT_LT(forward, 1e-12);
        EXPECT_LT(backward, 1e-12);
      } else {
        EXPECT_LT(forward, 3 * edge) << "landmark " << s;
        EXPECT_LT(backward, 3 * pair.source.mean_edge_length()) << "landmark " << t;
      }
    }
    const double ef = MeanEuclideanError(maps.forward, pair.target, pair.truth_forward);
    const double eb = MeanEuclideanError(maps.backward, pair.source, pair.truth_backward);
    std::printf("hot %.4f; hot_zoomout (anchor %g%s): forward %.4f backward %.4f\n", hot_error,
                anchor, pins ? ", pins" : "", ef, eb);
    EXPECT_LT(ef, 0.03);
    EXPECT_LT(eb, 0.03);
    EXPECT_LT(ef, hot_error) << "ZoomOut undoes HOT's stretch on a near-isometric pair";
    EXPECT_LT(ef, 0.3 * MeanEuclideanError(maps.forward, pair.target, pair.truth_forward_mirrored));
    const OrientationCheck flips = CheckOrientation(pair.source, pair.target, maps.forward);
    EXPECT_LE(flips.num_flipped, 0.05 * pair.source.num_faces());
  }
}

// The anchor to HOT's image keeps the refinement at HOT's layout: with a very large weight the
// map stays within a triangle or so of HOT's.
TEST(HotZoomOut, AStrongAnchorStaysAtHot) {
  const MatchingPair pair = testing::MakeEllipsoidPair(3, 3, 5, /*bumps=*/true);
  const InitialMaps hot = HotInitialMaps(pair.source, pair.target, pair.landmarks);
  HotZoomOutOptions anchored;
  anchored.anchor_weight = 1e4;
  const InitialMaps maps =
      HotZoomOutInitialMaps(pair.source, pair.target, pair.landmarks, {}, SmallZoomOut(), anchored);
  const Vertices a = maps.forward.Apply(pair.target.V(), pair.target.F());
  const Vertices h = hot.forward.Apply(pair.target.V(), pair.target.F());
  EXPECT_LT((a - h).rowwise().norm().maxCoeff(), 2 * pair.target.mean_edge_length());
}

TEST(HotZoomOut, IsSelectedByNameAndRefusesBadInput) {
  EXPECT_EQ(ParseInitMethod("hot_zoomout"), InitMethod::kHotZoomOut);
  EXPECT_STREQ(InitMethodName(InitMethod::kHotZoomOut), "hot_zoomout");
  const MatchingPair pair = testing::MakeEllipsoidPair(2, 2, 4);
  const auto message = [](auto&& f) { return testing::InputErrorMessage(f); };
  SpectralInitOptions off = SmallZoomOut();
  off.zoomout = false;
  EXPECT_NE(message([&] {
              HotZoomOutInitialMaps(pair.source, pair.target, pair.landmarks, {}, off);
            }).find("ZoomOut is off"),
            std::string::npos);
  HotZoomOutOptions negative;
  negative.anchor_weight = -1.0;
  EXPECT_NE(message([&] {
              HotZoomOutInitialMaps(pair.source, pair.target, pair.landmarks, {}, SmallZoomOut(),
                                    negative);
            }).find("anchor_weight"),
            std::string::npos);
  LandmarkPairs two;
  two.pairs = {pair.landmarks.pairs[0], pair.landmarks.pairs[1]};
  EXPECT_NE(message([&] {
              HotZoomOutInitialMaps(pair.source, pair.target, two, {}, SmallZoomOut());
            }).find("at least 3"),
            std::string::npos);
  const MatchingPair torus = testing::MakeTorusPair(12, 6, 12, 6);
  InitOptions options;
  options.method = InitMethod::kHotZoomOut;
  options.spectral = SmallZoomOut();
  EXPECT_NE(message([&] {
              ComputeInitialMaps(torus.source, torus.target, torus.landmarks, options);
            }).find("genus 1"),
            std::string::npos);
}

// On vertex maps the surface-map conversion is the vertex-map one.
TEST(FunctionalMapFromSurfaceMap, AgreesWithTheVertexMapConversionOnVertices) {
  const MatchingPair pair = testing::MakeEllipsoidPair(2, 2, 4);
  const LaplaceSpectrum A = ComputeLaplaceSpectrum(pair.target, 12);
  const LaplaceSpectrum B = ComputeLaplaceSpectrum(pair.source, 10);
  Eigen::VectorXi T_BA(pair.source.num_vertices());
  for (int v = 0; v < T_BA.size(); ++v) T_BA(v) = (7 * v) % pair.target.num_vertices();
  const Eigen::MatrixXd expected = FunctionalMapFromVertexMap(T_BA, A, B, 12, 10);
  const Eigen::MatrixXd got = FunctionalMapFromSurfaceMap(
      SurfaceMap::FromVertexMap(T_BA, pair.target.F()), pair.target.F(), A, B, 12, 10);
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(FunctionalMapFromSurfaceMap(SurfaceMap::FromVertexMap(T_BA, pair.target.F()),
                                           pair.target.F(), A, B, 13, 10),
               InputError);
}

}  // namespace
}  // namespace libmatch
