#include "libmatch/init/protrusion_cones.h"

#include <gtest/gtest.h>

#include <cmath>

#include "init_test_meshes.h"
#include "libmatch/eval/distortion.h"
#include "libmatch/init/hyperbolic_orbifold.h"
#include "libmatch/init/landmark_distances.h"
#include "libmatch/util/error.h"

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

// Whether target vertex t is within 0.05 √area of source vertex s's image under `truth` (#V×3).
bool AtImage(const MatchingPair& pair, const Vertices& truth, int s, int t) {
  const double scale = std::sqrt(pair.target.total_area());
  return (truth.row(s) - pair.target.V().row(t)).norm() / scale < 0.05;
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
  for (const auto& [s, t] : match.pairs)
    EXPECT_TRUE(AtImage(pair, pair.truth_forward, s, t)) << s << " -> " << t;
  ProtrusionConeOptions off;
  off.enabled = false;
  EXPECT_TRUE(MatchProtrusionTips(pair.source, pair.target, pair.landmarks, off).pairs.empty());
  ProtrusionConeOptions strict;
  strict.max_mismatch = 1e-6;  // no pair is that close
  EXPECT_TRUE(MatchProtrusionTips(pair.source, pair.target, pair.landmarks, strict).pairs.empty());
}

// Vertex maps of a guide: each row of `images` (#rows×3 points on `mesh`) to its nearest vertex.
Eigen::VectorXi NearestVertices(const Vertices& images, const TriangleMesh& mesh) {
  Eigen::VectorXi out(images.rows());
  for (int i = 0; i < images.rows(); ++i)
    (mesh.V().rowwise() - images.row(i)).rowwise().squaredNorm().minCoeff(&out(i));
  return out;
}

// The true guide, and the one composed with the shapes' mirror x ↦ −x (backward: each target
// vertex to the source vertex whose mirrored image is nearest).
ProtrusionGuide TrueGuide(const MatchingPair& pair) {
  return {NearestVertices(pair.truth_forward, pair.target),
          NearestVertices(pair.truth_backward, pair.source)};
}
ProtrusionGuide MirroredGuide(const MatchingPair& pair) {
  const TriangleMesh mirrored_images(pair.truth_forward_mirrored, pair.source.F());
  return {NearestVertices(pair.truth_forward_mirrored, pair.target),
          NearestVertices(pair.target.V(), mirrored_images)};
}

// The arms' pair with landmarks only on the mirror plane x = 0, so the landmark distances of the
// left and the right arm's tips are the same: only a guide can tell them apart.
MatchingPair SymmetricLandmarksArmsPair() {
  MatchingPair pair = ArmsPair();
  pair.landmarks.pairs.clear();
  const Eigen::RowVector3d directions[] = {
      {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, 0.6, -0.8}};
  for (const Eigen::RowVector3d& d : directions) {
    // Source vertices are radial images of unit directions d: (1.5 x, y, 0.7 z) × radius.
    Eigen::MatrixXd dirs = pair.source.V();
    dirs.col(0) /= 1.5;
    dirs.col(2) /= 0.7;
    dirs.rowwise().normalize();
    int s = 0;
    (dirs.rowwise() - d).rowwise().squaredNorm().minCoeff(&s);
    int t = 0;
    (pair.target.V().rowwise() - pair.truth_forward.row(s)).rowwise().squaredNorm().minCoeff(&t);
    pair.landmarks.pairs.emplace_back(s, t);
  }
  return pair;
}

// The guide decides what the landmark distances cannot: with landmarks on the mirror plane, the
// pairs follow the guide, the true one or the mirrored one; the guide is asked for once.
TEST(ProtrusionCones, GuideTellsApartTipsTheLandmarksCannot) {
  const MatchingPair pair = SymmetricLandmarksArmsPair();
  // The landmark distances alone pair some tip with the mirrored arm's.
  int wrong = 0;
  for (const auto& [s, t] : MatchProtrusionTips(pair.source, pair.target, pair.landmarks).pairs)
    wrong += !AtImage(pair, pair.truth_forward, s, t);
  EXPECT_GT(wrong, 0);
  for (const bool mirrored : {false, true}) {
    int calls = 0;
    const ProtrusionMatch match =
        MatchGuidedProtrusionTips(pair.source, pair.target, pair.landmarks, [&] {
          ++calls;
          return mirrored ? MirroredGuide(pair) : TrueGuide(pair);
        });
    EXPECT_EQ(calls, 1);
    ASSERT_EQ(match.pairs.size(), 4u) << (mirrored ? "mirrored" : "true") << " guide";
    ASSERT_EQ(match.guide_distance.size(), match.pairs.size());
    const Vertices& truth = mirrored ? pair.truth_forward_mirrored : pair.truth_forward;
    std::vector<int> arms(4, 0);
    for (size_t k = 0; k < match.pairs.size(); ++k) {
      const auto [s, t] = match.pairs[k];
      EXPECT_LT(match.guide_distance[k], ProtrusionConeOptions{}.max_guide_distance);
      EXPECT_LT(match.mismatch[k], ProtrusionConeOptions{}.max_mismatch);
      const int arm = ArmOf(pair.source.V().row(s));
      ASSERT_GE(arm, 0) << "source tip " << s << " is on no arm";
      ++arms[arm];
      EXPECT_GT(pair.source.V().row(s).norm(), 2.5) << "source tip " << s << " is not an arm's end";
      EXPECT_TRUE(AtImage(pair, truth, s, t))
          << (mirrored ? "mirrored" : "true") << " guide: " << s << " -> " << t;
    }
    EXPECT_EQ(arms, std::vector<int>(4, 1)) << (mirrored ? "mirrored" : "true") << " guide";
  }
}

// A guide far from every pair vetoes them all; tip cones keep their separation; no candidate tips:
// the guide is never asked for; a guide that does not fit the meshes is refused.
TEST(ProtrusionCones, GuideVetoesAndIsComputedOnlyWhenNeeded) {
  const MatchingPair pair = ArmsPair();
  ProtrusionGuide constant = TrueGuide(pair);
  constant.forward.setZero();
  constant.backward.setZero();
  EXPECT_TRUE(MatchGuidedProtrusionTips(pair.source, pair.target, pair.landmarks, [&] {
                return constant;
              }).pairs.empty());
  ProtrusionConeOptions apart;
  apart.min_tip_separation = 100.0;  // farther than any two tips: one pair only
  EXPECT_EQ(MatchGuidedProtrusionTips(
                pair.source, pair.target, pair.landmarks, [&] { return TrueGuide(pair); }, apart)
                .pairs.size(),
            1u);
  ProtrusionConeOptions high;
  high.min_prominence = 100.0;  // far above any tip
  int calls = 0;
  EXPECT_TRUE(MatchGuidedProtrusionTips(
                  pair.source, pair.target, pair.landmarks,
                  [&] {
                    ++calls;
                    return TrueGuide(pair);
                  },
                  high)
                  .pairs.empty());
  EXPECT_EQ(calls, 0);
  ProtrusionGuide short_guide = TrueGuide(pair);
  short_guide.forward.conservativeResize(10);
  EXPECT_THROW(MatchGuidedProtrusionTips(pair.source, pair.target, pair.landmarks,
                                         [&] { return short_guide; }),
               InputError);
}

// A guide handed in (as hot_or_spectral hands in its spectral candidate) gives the same maps as
// the one HOT computes itself.
TEST(ProtrusionCones, HotTakesTheSpectralGuideItWouldCompute) {
  const MatchingPair pair = ArmsPair();
  const InitialMaps guide = SelectSpectralInitialMaps(pair.source, pair.target, pair.landmarks,
                                                      DefaultGuidanceCandidates())
                                .maps;
  HotInitReport own, given;
  const InitialMaps a = HotInitialMaps(pair.source, pair.target, pair.landmarks, {}, &own);
  const InitialMaps b =
      HotInitialMaps(pair.source, pair.target, pair.landmarks, {}, &given, &guide);
  ASSERT_EQ(own.protrusions.pairs.size(), 4u);
  EXPECT_EQ(own.protrusions.pairs, given.protrusions.pairs);
  for (int v = 0; v < a.forward.size(); ++v) {
    ASSERT_EQ(a.forward[v].face, b.forward[v].face) << v;
    ASSERT_EQ(a.forward[v].bary, b.forward[v].bary) << v;
  }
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
