#include "libmatch/init/spectral_init.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "init_test_meshes.h"
#include "libmatch/init/initial_maps.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

using testing::MatchingPair;

SpectralInitOptions SmallMeshOptions() {
  SpectralInitOptions o;
  o.num_eigs_fmap = 30;
  o.zoomout_start = 15;
  o.zoomout_end = 60;
  return o;
}

TEST(SpectralInit, EllipsoidSelfMapAcrossRemeshingAndMotionIsAccurateInBothDirections) {
  const MatchingPair pair = testing::MakeEllipsoidPair();
  const InitialMaps maps =
      SpectralInitialMaps(pair.source, pair.target, pair.landmarks, SmallMeshOptions());
  ASSERT_EQ(maps.forward.size(), pair.source.num_vertices());
  ASSERT_EQ(maps.backward.size(), pair.target.num_vertices());
  maps.forward.Check(pair.target.num_faces());
  maps.backward.Check(pair.source.num_faces());
  const double fwd = MeanEuclideanError(maps.forward, pair.target, pair.truth_forward);
  const double bwd = MeanEuclideanError(maps.backward, pair.source, pair.truth_backward);
  const double mirrored =
      MeanEuclideanError(maps.forward, pair.target, pair.truth_forward_mirrored);
  std::printf("ellipsoid: forward %.4f backward %.4f (against mirrored truth %.4f)\n", fwd, bwd,
              mirrored);
  // Measured: forward 0.0072, backward 0.0057 (mirrored 0.40); bounds leave headroom.
  EXPECT_LT(fwd, 0.03);
  EXPECT_LT(bwd, 0.03);
  // Symmetry: the landmarks pick the right side.
  EXPECT_GT(mirrored, 5 * fwd);
}

TEST(SpectralInit, ZoomOutImprovesOnACoarseFunctionalMap) {
  // On the bumpy ellipsoid a 4×4 map cannot place the bumps; ZoomOut to 60 can. (On smooth
  // ellipsoids the first eigenfunctions are nearly the coordinates and even 4×4 is accurate.)
  const MatchingPair pair = testing::MakeEllipsoidPair(3, 4, 4, /*bumps=*/true);
  SpectralInitOptions plain = SmallMeshOptions();
  plain.num_eigs_fmap = 4;
  plain.zoomout = false;
  SpectralInitOptions zoomed = plain;
  zoomed.zoomout = true;
  zoomed.zoomout_start = 4;
  const InitialMaps fm = SpectralInitialMaps(pair.source, pair.target, pair.landmarks, plain);
  const InitialMaps zo = SpectralInitialMaps(pair.source, pair.target, pair.landmarks, zoomed);
  const double e_fm = MeanEuclideanError(fm.forward, pair.target, pair.truth_forward);
  const double e_zo = MeanEuclideanError(zo.forward, pair.target, pair.truth_forward);
  std::printf("ellipsoid: FM %.4f, ZoomOut %.4f\n", e_fm, e_zo);
  EXPECT_LT(e_zo, 0.7 * e_fm);  // measured 0.0062 vs 0.0112
}

TEST(SpectralInit, TorusSelfMapAcrossRemeshingIsAccurateAndNotMirrored) {
  const MatchingPair pair = testing::MakeTorusPair();
  const InitialMaps maps =
      SpectralInitialMaps(pair.source, pair.target, pair.landmarks, SmallMeshOptions());
  const double fwd = MeanEuclideanError(maps.forward, pair.target, pair.truth_forward);
  const double bwd = MeanEuclideanError(maps.backward, pair.source, pair.truth_backward);
  const double mirrored =
      MeanEuclideanError(maps.forward, pair.target, pair.truth_forward_mirrored);
  std::printf("torus: forward %.4f backward %.4f (against mirrored truth %.4f)\n", fwd, bwd,
              mirrored);
  // Measured: forward 0.0087, backward 0.0075 (mirrored 0.29).
  EXPECT_LT(fwd, 0.03);
  EXPECT_LT(bwd, 0.03);
  EXPECT_GT(mirrored, 5 * fwd);
}

TEST(SpectralInit, VertexOutputLandsOnTargetVertices) {
  const MatchingPair pair = testing::MakeEllipsoidPair(2, 3, 4);
  SpectralInitOptions o = SmallMeshOptions();
  o.zoomout_end = 40;
  o.refine_to_surface_points = false;
  const InitialMaps maps = SpectralInitialMaps(pair.source, pair.target, pair.landmarks, o);
  for (int i = 0; i < maps.forward.size(); ++i)
    EXPECT_DOUBLE_EQ(maps.forward[i].bary.maxCoeff(), 1.0);
}

TEST(SpectralInit, RefusesBadLandmarksAndOptions) {
  const MatchingPair pair = testing::MakeEllipsoidPair(2, 2, 3);
  SpectralInitOptions o = SmallMeshOptions();
  o.zoomout_end = 40;
  LandmarkPairs none;
  EXPECT_THROW(SpectralInitialMaps(pair.source, pair.target, none, o), InputError);
  LandmarkPairs out_of_range = pair.landmarks;
  out_of_range.pairs.emplace_back(pair.source.num_vertices(), 0);
  EXPECT_THROW(SpectralInitialMaps(pair.source, pair.target, out_of_range, o), InputError);
  LandmarkPairs repeated = pair.landmarks;
  repeated.pairs.push_back(repeated.pairs.front());
  EXPECT_THROW(SpectralInitialMaps(pair.source, pair.target, repeated, o), InputError);
  SpectralInitOptions bad = o;
  bad.zoomout_start = 50;
  EXPECT_THROW(SpectralInitialMaps(pair.source, pair.target, pair.landmarks, bad), InputError);
  SpectralInitOptions too_big = o;
  too_big.zoomout_end = 5000;
  EXPECT_THROW(SpectralInitialMaps(pair.source, pair.target, pair.landmarks, too_big), InputError);
}

TEST(InitialMaps, DispatchByNameMatchesTheDirectCall) {
  const MatchingPair pair = testing::MakeEllipsoidPair(2, 3, 4);
  InitOptions o;
  o.method = ParseInitMethod("spectral");
  o.spectral = SmallMeshOptions();
  o.spectral.zoomout_end = 40;
  const InitialMaps a = ComputeInitialMaps(pair.source, pair.target, pair.landmarks, o);
  const InitialMaps b = SpectralInitialMaps(pair.source, pair.target, pair.landmarks, o.spectral);
  for (int i = 0; i < a.forward.size(); ++i) {
    EXPECT_EQ(a.forward[i].face, b.forward[i].face);
    EXPECT_EQ(a.forward[i].bary, b.forward[i].bary);
  }
  EXPECT_EQ(ParseInitMethod("orbifold"), InitMethod::kOrbifold);
  EXPECT_STREQ(InitMethodName(ParseInitMethod("nearest")), "nearest");
  EXPECT_THROW(ParseInitMethod("bogus"), InputError);
}

}  // namespace
}  // namespace libmatch
