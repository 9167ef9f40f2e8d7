// Real-data check (skipped without ../shared/data): FAUST_r ground-truth files read as the
// format says (1-based, line k ↔ line k) give zero error for the map they define, and the
// mirrored ground truth is far from it.
#include <gtest/gtest.h>

#include "libmatch/eval/map_evaluation.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "test_support.h"

namespace libmatch {
namespace {

TEST(FaustData, GroundTruthMapOfAShapeOntoItselfHasZeroErrorAndFarSymmetricError) {
  LIBMATCH_REQUIRE_SHARED_DATA(data);
  const TriangleMesh mesh = LoadMesh(data + "/faust_r/off/tr_reg_002.off").mesh;
  const std::vector<int> ids =
      ReadFaustVts(data + "/faust_r/corres/tr_reg_002.vts", mesh.num_vertices());
  const std::vector<int> sym =
      ReadFaustVts(data + "/faust_r/corres/tr_reg_002.sym.vts", mesh.num_vertices());
  const Eigen::VectorXi a = Eigen::Map<const Eigen::VectorXi>(ids.data(), ids.size());
  const Eigen::VectorXi s = Eigen::Map<const Eigen::VectorXi>(sym.data(), sym.size());
  // Only the first 400 lines: enough to see the effect, fast enough for the suite.
  const Eigen::VectorXi s400 = s.head(400);
  const GroundTruth gt = GroundTruthFromVertexPairs(a.head(400), a.head(400), mesh.F(), &s400);
  const SurfaceMap identity = SurfaceMap::FromVertexMap(
      Eigen::VectorXi::LinSpaced(mesh.num_vertices(), 0, mesh.num_vertices() - 1), mesh.F());
  EvaluationOptions options;
  options.geodesic.method = GeodesicMethod::kHeat;
  options.geodesic.deviation_samples = 2;
  const MapEvaluation e = EvaluateMap(mesh, mesh, identity, &gt, nullptr, options);
  EXPECT_LT(e.geodesic->stats.max, 1e-9);
  EXPECT_GT(e.geodesic->mean_symmetric, 0.1) << "left and right must be far apart";
  EXPECT_LT(e.geodesic->heat_deviation.field_mean_abs, 0.03);
  std::printf(
      "FAUST_r tr_reg_002: mean error vs mirrored ground truth %.3f; heat vs exact mean %.4f max "
      "%.4f\n",
      e.geodesic->mean_symmetric, e.geodesic->heat_deviation.field_mean_abs,
      e.geodesic->heat_deviation.field_max_abs);
}

}  // namespace
}  // namespace libmatch
