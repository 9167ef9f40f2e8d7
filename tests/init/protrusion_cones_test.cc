#include "libmatch/init/protrusion_cones.h"

#include <gtest/gtest.h>

#include <cmath>

#include "init_test_meshes.h"
#include "libmatch/eval/distortion.h"
#include "libmatch/init/hyperbolic_orbifold.h"
#include "libmatch/init/landmark_distances.h"

namespace libmatch {
namespace {

using testing::MatchingPair;

// Four long arms (symmetric under x ↦ −x), longer on the target; the landmarks on the body only.
MatchingPair ArmsPair() { return testing::MakeEllipsoidPair(4, 4, 6, true, 2.5, 0.02, 3.2); }

std::vector<int> Side(const LandmarkPairs& lm, bool source) {
  std::vector<int> v;
  for (const auto& [a, b] : lm.pairs) v.push_back(source ? a : b);
  return v;
}

// The arm directions of MakeEllipsoidPair's bumps, on the source (before the target's motion).
const Eigen::RowVector3d kArms[] = {
    {0.8, 0.6, 0.0}, {-0.8, 0.6, 0.0}, {0.5, -0.5, 0.7}, {-0.5, -0.5, 0.7}};

int ArmOf(const Eigen::RowVector3d& p) {
  int best = -1;
  double best_dot = 0.9;  // within ~25° of the arm's axis
  for (int a = 0; a < 4; ++a) {
    const Eigen::RowVector3d d(kArms[a].x() * 1.5, kArms[a].y(), kArms[a].z() * 0.7);
    const double dot = p.normalized().dot(d.normalized());
    if (dot > best_dot) best_dot = dot, best = a;
  }
  return best;
}

// The tips found are the four arm ends, each the most prominent maximum on its arm, and a
// prominence threshold above every arm leaves none.
TEST(ProtrusionCones, FindsTheTipsOfTheArms) {
  const MatchingPair pair = ArmsPair();
  const TriangleMesh& m = pair.source;
  const Eigen::MatrixXd D = LandmarkEdgeDistances(m.V(), m.F(), Side(pair.landmarks, true));
  const std::vector<ProtrusionTip> tips = ProtrusionTips(m, D, 0.15);
  ASSERT_GE(tips.size(), 4u);
  std::vector<int> found(4, 0);
  for (size_t k = 0; k < 4; ++k) {
    const int arm = ArmOf(m.V().row(tips[k].vertex));
    ASSERT_GE(arm, 0) << "tip " << k << " is on no arm";
    ++found[arm];
    EXPECT_GT(m.V().row(tips[k].vertex).norm(), 2.5) << "tip " << k << " is not at the arm's end";
    EXPECT_LE(tips[k].prominence, tips[k].height + 1e-12);
    if (k > 0) {
      EXPECT_LE(tips[k].prominence, tips[k - 1].prominence);
    }
  }
  EXPECT_EQ(found, std::vector<int>(4, 1));
  EXPECT_TRUE(ProtrusionTips(m, D, tips[0].height + 1.0).empty());
}

// Matching pairs every source tip with the tip of the same arm on the target (the shape is
// symmetric, so only the landmark distances tell the left arm from the right one).
TEST(ProtrusionCones, MatchesTipsOfTheSameArm) {
  const MatchingPair pair = ArmsPair();
  const ProtrusionMatch match = MatchProtrusionTips(pair.source, pair.target, pair.landmarks);
  ASSERT_EQ(match.pairs.size(), 4u);
  for (const auto& [s, t] : match.pairs) {
    const double scale = std::sqrt(pair.target.total_area());
    EXPECT_LT((pair.truth_forward.row(s) - pair.target.V().row(t)).norm() / scale, 0.05)
        << s << " -> " << t;
  }
  ProtrusionConeOptions off;
  off.enabled = false;
  EXPECT_TRUE(MatchProtrusionTips(pair.source, pair.target, pair.landmarks, off).pairs.empty());
  ProtrusionConeOptions strict;
  strict.max_mismatch = 1e-6;  // no pair is that close
  EXPECT_TRUE(MatchProtrusionTips(pair.source, pair.target, pair.landmarks, strict).pairs.empty());
}

// With the arms' tips as extra cones HOT keeps its guarantees (landmarks exact, no flipped
// embedded triangle, few flipped mapped triangles) and maps the arms far better than with the
// landmarks alone, which crush them.
TEST(ProtrusionCones, MakeHotAccurateOnArmsWithoutLandmarks) {
  const MatchingPair pair = ArmsPair();
  HotInitOptions plain;
  plain.protrusion_cones.enabled = false;
  const InitialMaps without = HotInitialMaps(pair.source, pair.target, pair.landmarks, plain);
  HotInitReport report;
  const InitialMaps with = HotInitialMaps(pair.source, pair.target, pair.landmarks, {}, &report);
  EXPECT_EQ(report.num_cones, pair.landmarks.size() + 4);
  // Mean error over the arms' outer halves, where a crushed arm goes wrong.
  auto arm_error = [&](const SurfaceMap& P) {
    double sum = 0.0;
    int count = 0;
    for (int v = 0; v < P.size(); ++v)
      if (ArmOf(pair.source.V().row(v)) >= 0 && pair.source.V().row(v).norm() > 2.0) {
        sum += (P[v].Evaluate(pair.target.V(), pair.target.F()) - pair.truth_forward.row(v)).norm();
        ++count;
      }
    return sum / count / std::sqrt(pair.target.total_area());
  };
  const double a_without = arm_error(without.forward), a_with = arm_error(with.forward);
  const double e_with = MeanEuclideanError(with.forward, pair.target, pair.truth_forward);
  const double b_with = MeanEuclideanError(with.backward, pair.source, pair.truth_backward);
  std::printf("hot on arms: arm error %.4f without tip cones, %.4f with; mean %.4f / %.4f\n",
              a_without, a_with, e_with, b_with);
  EXPECT_LT(a_with, 0.5 * a_without);
  EXPECT_LT(e_with, 0.03);
  EXPECT_LT(b_with, 0.03);
  for (const auto& [s, t] : pair.landmarks.pairs) {
    EXPECT_LT((with.forward[s].Evaluate(pair.target.V(), pair.target.F()) - pair.target.V().row(t))
                  .norm(),
              1e-12);
    EXPECT_LT((with.backward[t].Evaluate(pair.source.V(), pair.source.F()) - pair.source.V().row(s))
                  .norm(),
              1e-12);
  }
  EXPECT_LE(CheckOrientation(pair.source, pair.target, with.forward).num_flipped,
            0.005 * pair.source.num_faces());
  EXPECT_LE(CheckOrientation(pair.target, pair.source, with.backward).num_flipped,
            0.005 * pair.target.num_faces());
  std::vector<int> cones = Side(pair.landmarks, true);
  for (const auto& [s, t] : report.protrusions.pairs) cones.push_back(s);
  std::vector<int> ordered;
  for (int k : ConeCutOrder(pair.source, cones)) ordered.push_back(cones[k]);
  const HyperbolicEmbedding e = HyperbolicTutteEmbedding(pair.source, ordered);
  const Eigen::VectorXd areas = HyperbolicSignedAreas(e);
  EXPECT_GT(areas.minCoeff(), 0.0);
  int in_charts = 0;
  for (int i = 0; i < e.chart.size(); ++i) in_charts += e.chart(i) > 0;
  std::printf("embedding with tip cones: smallest area %.3g, %d vertices in corner charts\n",
              areas.minCoeff(), in_charts);
}

}  // namespace
}  // namespace libmatch
