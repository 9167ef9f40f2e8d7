// Data test (skips without ../shared/data): the quality reference on FAUST_r 000→010.
#include <gtest/gtest.h>

#include <cmath>

#include "libmatch/eval/distortion.h"
#include "libmatch/eval/euclidean_error.h"
#include "libmatch/init/hyperbolic_orbifold.h"
#include "libmatch/init/spectral_init.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "test_support.h"

namespace libmatch {
namespace {

// FAUST_r 000 → 010, its dense ground truth and the 7 protocol landmarks (lines 0, 800, …, 4800).
struct FaustPair {
  TriangleMesh src, tgt;
  std::vector<int> gs, gt;
  LandmarkPairs lm;
};
FaustPair LoadFaust000To010(const std::string& data) {
  const std::string dir = data + "/faust_r";
  FaustPair p{LoadMesh(dir + "/off/tr_reg_000.off").mesh,
              LoadMesh(dir + "/off/tr_reg_010.off").mesh,
              {},
              {},
              {}};
  p.gs = ReadFaustVts(dir + "/corres/tr_reg_000.vts", p.src.num_vertices());
  p.gt = ReadFaustVts(dir + "/corres/tr_reg_010.vts", p.tgt.num_vertices());
  for (int line = 0; line < 5000; line += 800) p.lm.pairs.emplace_back(p.gs[line], p.gt[line]);
  return p;
}

TEST(FaustData, SpectralInitFrom7LandmarksIsAccurateAndNotMirrored) {
  LIBMATCH_REQUIRE_SHARED_DATA(data);
  const FaustPair pair = LoadFaust000To010(data);
  const TriangleMesh &src = pair.src, &tgt = pair.tgt;
  const std::vector<int>&gs = pair.gs, &gt = pair.gt;
  const LandmarkPairs& lm = pair.lm;
  const auto gt_sym = ReadFaustVts(data + "/faust_r/corres/tr_reg_010.sym.vts", tgt.num_vertices());
  const InitialMaps maps = SpectralInitialMaps(src, tgt, lm);
  // Euclidean stand-in for the geodesic error (a lower bound); measured 0.0145 forward, 0.0152
  // backward (geodesic, heat method: 0.0154). The target is 0.02 geodesic.
  const double fwd = MeanEuclideanError(maps.forward, tgt, gs, gt);
  const double bwd = MeanEuclideanError(maps.backward, src, gt, gs);
  EXPECT_LT(fwd, 0.02);
  EXPECT_LT(bwd, 0.02);
  EXPECT_GT(MeanEuclideanError(maps.forward, tgt, gs, gt_sym), 10 * fwd);
}

// HOT from the 7 protocol landmarks (arbitrary points, none on the hands): the protrusion-tip
// cones keep the arms in place (without them the mean was 0.110 geodesic, an arm on the torso)
// and the corner charts resolve the hand crushed towards its tip cone (124 flipped mapped
// triangles without them, 25 with).
TEST(FaustData, HotFrom7LandmarksIsAccurateAndBijective) {
  LIBMATCH_REQUIRE_SHARED_DATA(data);
  const FaustPair pair = LoadFaust000To010(data);
  const TriangleMesh &src = pair.src, &tgt = pair.tgt;
  const std::vector<int>&gs = pair.gs, &gt = pair.gt;
  const LandmarkPairs& lm = pair.lm;
  HotInitReport report;
  const InitialMaps maps = HotInitialMaps(src, tgt, lm, {}, &report);
  // Euclidean stand-in for the geodesic error (measured 0.0287 geodesic forward).
  const double fwd = MeanEuclideanError(maps.forward, tgt, gs, gt);
  const double bwd = MeanEuclideanError(maps.backward, src, gt, gs);
  std::printf("hot: %d cones, errors %.4f / %.4f\n", report.num_cones, fwd, bwd);
  EXPECT_GT(report.num_cones, 7);
  EXPECT_LT(fwd, 0.04);
  EXPECT_LT(bwd, 0.04);
  EXPECT_LE(CheckOrientation(src, tgt, maps.forward).num_flipped, 0.005 * src.num_faces());
  EXPECT_LE(CheckOrientation(tgt, src, maps.backward).num_flipped, 0.005 * tgt.num_faces());
}

}  // namespace
}  // namespace libmatch
