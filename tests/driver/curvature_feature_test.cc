// The matcher's curvature feature channel (MatcherOptions::curvature_feature_weight): on two flat
// sheets with one bump each, at different places, it moves the map of the source's bump towards
// the target's bump, where the elastic energy alone barely moves it; weight 0 is the plain run;
// the final read-out can leave the channel out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include "libmatch/driver/config.h"
#include "libmatch/driver/match_pipeline.h"
#include "libmatch/driver/matcher.h"
#include "libmatch/eval/curvature.h"
#include "libmatch/eval/distortion.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

// A 1×1 sheet (24×24 cells) with a Gaussian bump centred at (cx, 0.5), scaled to unit area.
TriangleMesh BumpSheet(double cx) {
  const TriangleMesh grid = MakeGrid(24, 24);
  Vertices V = grid.V();
  for (int i = 0; i < V.rows(); ++i) {
    const double dx = V(i, 0) - cx, dy = V(i, 1) - 0.5;
    V(i, 2) = 0.12 * std::exp(-(dx * dx + dy * dy) / (2 * 0.07 * 0.07));
  }
  const TriangleMesh bumped = grid.WithVertices(V);
  return grid.WithVertices(V / std::sqrt(bumped.total_area()));
}

int Apex(const TriangleMesh& mesh) {
  int best = 0;
  for (int i = 1; i < mesh.num_vertices(); ++i)
    if (mesh.V()(i, 2) > mesh.V()(best, 2)) best = i;
  return best;
}

MatcherOptions Options(double feature_weight) {
  MatcherOptions o;
  o.model = MatchModel::kBijective;
  o.elastic.alpha = 20;
  o.elastic.eta = 0.0005;
  o.beta = Schedule::Linear(1e3, 2e4, 10);
  o.gamma = Schedule::Constant(2e4);
  o.eta = Schedule::Constant(o.elastic.eta);
  o.max_iterations = 12;
  o.threads = 1;
  o.solver.threads = 1;
  o.diagnostics_interval = 0;
  o.curvature_feature_weight = feature_weight;
  return o;
}

// The identity of two meshes of the same grid: vertex i ↦ vertex i, (x, y) ↦ (x, y).
SurfaceMap IdentityMap(const TriangleMesh& from, const TriangleMesh& onto) {
  Eigen::VectorXi identity(from.num_vertices());
  for (int i = 0; i < identity.size(); ++i) identity(i) = i;
  return SurfaceMap::FromVertexMap(identity, onto.F());
}

struct Result {
  double apex_distance;  // |P(source apex) − target apex|
  double curvature_error;
  MatchState state;
  IterationRecord last;
};

Result RunPair(const TriangleMesh& source, const TriangleMesh& target, double w,
               const MatcherOptions* options = nullptr) {
  // The identity of the grid, so the bumps are apart.
  Matcher matcher(source, target, options ? *options : Options(w));
  matcher.Initialize(IdentityMap(source, target), IdentityMap(target, source));
  Result r;
  while (!matcher.Done()) r.last = matcher.Iterate();
  r.state = matcher.state();
  const Eigen::RowVector3d image = r.state.P[Apex(source)].Evaluate(target.V(), target.F());
  r.apex_distance = (image - target.V().row(Apex(target))).norm();
  r.curvature_error = MeanCurvatureError(source, target, r.state.P);
  return r;
}

TEST(CurvatureFeature, PullsTheBumpOntoTheBump) {
  const TriangleMesh source = BumpSheet(0.4), target = BumpSheet(0.6);
  const double apart = (source.V().row(Apex(source)) - target.V().row(Apex(target))).norm();
  const Result plain = RunPair(source, target, 0.0);
  const Result with = RunPair(source, target, 1e-3);
  EXPECT_EQ(plain.last.feature, 0.0);
  EXPECT_GT(with.last.feature, 0.0);
  // Without the channel the apex's image stays far from the target's apex; with it, close.
  EXPECT_GT(plain.apex_distance, 0.5 * apart) << "plain " << plain.apex_distance;
  EXPECT_LT(with.apex_distance, 0.25 * apart)
      << "with " << with.apex_distance << ", plain " << plain.apex_distance << ", apart " << apart;
  EXPECT_LT(with.curvature_error, 0.5 * plain.curvature_error);
  // Fading (κ = w·β(0) throughout, β ramping 1e3 → 2e4): at the same w the channel ends 20×
  // weaker and the apex stays; with 20·w it ends at the unfaded weight and pulls like it.
  MatcherOptions fade = Options(1e-3);
  fade.curvature_feature_fade = true;
  const Result faded = RunPair(source, target, 1e-3, &fade);
  EXPECT_GT(faded.last.feature, 0.0);
  EXPECT_LT(faded.last.feature, with.last.feature);
  fade.curvature_feature_weight = 2e-2;
  const Result strong = RunPair(source, target, 2e-2, &fade);
  EXPECT_LT(strong.apex_distance, 0.25 * apart) << "faded from 20 w: " << strong.apex_distance;
  // The injective model (P-step positions weighed by 1, κ = w): the same pull.
  MatcherOptions injective = Options(0.0);
  injective.model = MatchModel::kInjective;
  const Result plain_injective = RunPair(source, target, 0.0, &injective);
  injective.curvature_feature_weight = 1e-3;
  const Result with_injective = RunPair(source, target, 1e-3, &injective);
  EXPECT_LT(with_injective.apex_distance, 0.5 * plain_injective.apex_distance)
      << "injective: with " << with_injective.apex_distance << ", plain "
      << plain_injective.apex_distance;
}

TEST(CurvatureFeature, ZeroWeightIsThePlainRunAndBadWeightsAreRefused) {
  const TriangleMesh source = BumpSheet(0.45), target = BumpSheet(0.55);
  const SurfaceMap P0 = IdentityMap(source, target), Q0 = IdentityMap(target, source);
  MatcherOptions a = Options(0.0), b = Options(0.0);
  b.curvature_feature_estimator = CurvatureEstimator::kRobust;  // unused at weight 0
  a.max_iterations = b.max_iterations = 3;
  Matcher ma(source, target, a), mb(source, target, b);
  ma.Initialize(P0, Q0);
  mb.Initialize(P0, Q0);
  ma.Run();
  mb.Run();
  EXPECT_EQ(mb.curvature_feature_seconds(), 0.0);
  ASSERT_EQ(ma.state().Y, mb.state().Y);
  for (int i = 0; i < ma.state().P.size(); ++i) {
    ASSERT_EQ(ma.state().P[i].face, mb.state().P[i].face);
    ASSERT_EQ(ma.state().P[i].bary, mb.state().P[i].bary);
  }
  for (double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    MatcherOptions o = Options(bad);
    EXPECT_THROW(Matcher(source, target, o), InputError) << bad;
  }
  for (double bad : {0.0, 1.5, std::nan("")}) {
    MatcherOptions o = Options(1e-3);
    o.curvature_feature_quantile = bad;
    EXPECT_THROW(Matcher(source, target, o), InputError) << bad;
  }
  MatcherOptions negative_rounds = Options(1e-3);
  negative_rounds.curvature_feature_smoothing = -1;
  EXPECT_THROW(Matcher(source, target, negative_rounds), InputError);
}

// MatcherOptions::final_projection_curvature_scale: at 0 the read-out is the plain projection of
// the final deformed meshes, bit for bit (the run itself keeps the channel); at 1 (the default) it
// keeps the channel and lands elsewhere. The projection guard keeps holding in the read-out.
TEST(CurvatureFeature, FinalReadOutWithoutTheChannelIsThePlainProjection) {
  const TriangleMesh source = BumpSheet(0.4), target = BumpSheet(0.6);
  const SurfaceMap P0 = IdentityMap(source, target), Q0 = IdentityMap(target, source);
  struct ReadOut {
    MatchState state;
    Matcher::FinalProjectionReport report;
  };
  const auto read_out = [&](double scale, bool guard) {
    MatcherOptions o = Options(1e-3);
    o.reorder_meshes = false;  // the reference projector below works on the meshes as given
    o.projection_guard = guard;
    o.final_projection_curvature_scale = scale;
    Matcher matcher(source, target, o);
    matcher.Initialize(P0, Q0);
    matcher.Run();
    ReadOut r;
    r.report = matcher.ProjectFinal();
    r.state = matcher.state();
    return r;
  };
  const ReadOut plain = read_out(0.0, false), channel = read_out(1.0, false);
  ASSERT_EQ(plain.state.Y, channel.state.Y) << "the read-out must not change the run";
  ASSERT_EQ(plain.state.Ytilde, channel.state.Ytilde);

  // The exact 6-D projections of the final Y (with Ỹ) and Ỹ (with Y) at the last weights.
  const MatcherOptions o = Options(1e-3);
  const double beta = o.beta(o.max_iterations - 1), gamma = o.gamma(o.max_iterations - 1);
  Projector onto_target(target.F(), target.V());
  onto_target.SetSecondary(plain.state.Ytilde);
  const SurfaceMap P = onto_target.Project(plain.state.Y, &source.V(), beta, gamma, nullptr, 1);
  Projector onto_source(source.F(), source.V());
  onto_source.SetSecondary(plain.state.Y);
  const SurfaceMap Q =
      onto_source.Project(plain.state.Ytilde, &target.V(), beta, gamma, nullptr, 1);
  int p_differ = 0, q_differ = 0;
  for (int i = 0; i < P.size(); ++i) {
    ASSERT_EQ(plain.state.P[i].face, P[i].face) << "row " << i;
    ASSERT_EQ(plain.state.P[i].bary, P[i].bary) << "row " << i;
    p_differ += channel.state.P[i].face != P[i].face;
  }
  for (int j = 0; j < Q.size(); ++j) {
    ASSERT_EQ(plain.state.Q[j].face, Q[j].face) << "row " << j;
    ASSERT_EQ(plain.state.Q[j].bary, Q[j].bary) << "row " << j;
    q_differ += channel.state.Q[j].face != Q[j].face;
  }
  EXPECT_GT(p_differ, 0) << "the channel read-out should pull some rows elsewhere";
  EXPECT_GT(q_differ, 0);
  EXPECT_GT(plain.report.p_changed, 0) << "rows the plain read-out moves off the last P-step";
  EXPECT_EQ(plain.report.p_held_back + plain.report.q_held_back, 0) << "no guard, nothing reset";

  // With the projection guard the read-out folds no more than the identity (no flipped triangle).
  const ReadOut guarded = read_out(0.0, true);
  EXPECT_EQ(CheckOrientation(source, target, guarded.state.P).num_flipped, 0);
  EXPECT_EQ(CheckOrientation(target, source, guarded.state.Q).num_flipped, 0);

  MatcherOptions bad = Options(1e-3);
  for (double scale : {-0.5, std::nan("")}) {
    bad.final_projection_curvature_scale = scale;
    EXPECT_THROW(Matcher(source, target, bad), InputError) << scale;
  }
}

TEST(CurvatureFeature, ConfigReachesTheMatcherOptions) {
  const std::string dir = testing::MakeTempDir("curvature_feature_config");
  const std::string path = dir + "/c.yaml";
  std::ofstream(path) << "source: a.off\ntarget: b.off\n";
  const MatcherOptions off = ToMatcherOptions(LoadMatchConfig(path));
  EXPECT_EQ(off.curvature_feature_weight, 0.0);
  const MatcherOptions on = ToMatcherOptions(LoadMatchConfig(
      path, {"energy.curvature_feature_weight=3e-6", "energy.curvature_feature_estimator=robust",
             "energy.curvature_feature_quantile=0.9", "energy.curvature_feature_smoothing=5",
             "energy.curvature_feature_fade=true", "energy.curvature_feature_late_from=40",
             "energy.curvature_feature_late_smoothing=1"}));
  EXPECT_DOUBLE_EQ(on.curvature_feature_weight, 3e-6);
  EXPECT_EQ(on.curvature_feature_estimator, CurvatureEstimator::kRobust);
  EXPECT_DOUBLE_EQ(on.curvature_feature_quantile, 0.9);
  EXPECT_EQ(on.curvature_feature_smoothing, 5);
  EXPECT_TRUE(on.curvature_feature_fade);
  EXPECT_EQ(off.curvature_feature_late_from, -1);
  EXPECT_EQ(on.curvature_feature_late_from, 40);
  EXPECT_EQ(on.curvature_feature_late_smoothing, 1);
  EXPECT_THROW(LoadMatchConfig(path, {"energy.curvature_feature_late_smoothing=-1"}), InputError);
  EXPECT_EQ(on.final_projection_curvature_scale, 1.0);
  const MatcherOptions read_out = ToMatcherOptions(LoadMatchConfig(
      path, {"iterations.final_projection=true", "iterations.final_projection_curvature_scale=0"}));
  EXPECT_EQ(read_out.final_projection_curvature_scale, 0.0);
  // Without the final read-out the scale would act on nothing: refused, naming the field.
  try {
    LoadMatchConfig(path, {"iterations.final_projection_curvature_scale=0.3"});
    ADD_FAILURE() << "a read-out scale without iterations.final_projection was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("iterations.final_projection_curvature_scale"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadMatchConfig(path, {"iterations.final_projection=true",
                                      "iterations.final_projection_curvature_scale=-1"}),
               InputError);
}

// MatcherOptions::curvature_alignment_weight: the same features matched by the deformation steps
// (the channel in the projection off) move the deformed source's bump onto the target's, so the
// plain projection of Y maps bump to bump (apex 0.107 -> 0.012 from it, bumps 0.083 apart);
// weight 0 is the plain run bit for bit; bad weights and radii are refused. The term follows the
// local gradient of the target's feature at each anchor, so it pulls only within reach of it: with
// the bumps at 0.4 and 0.6 (2.9 widths apart, the source apex anchored in the target's flat
// surroundings) it does not (c 1: apex 0.199 -> 0.229), where the projection's channel, a global
// search, does (PullsTheBumpOntoTheBump).
TEST(CurvatureFeature, AlignmentInTheDeformationStepsCarriesTheBump) {
  const TriangleMesh source = BumpSheet(0.45), target = BumpSheet(0.55);
  const double apart = (source.V().row(Apex(source)) - target.V().row(Apex(target))).norm();
  const Result plain = RunPair(source, target, 0.0);
  MatcherOptions o = Options(0.0);
  o.curvature_alignment_weight = 1e-3;
  const Result aligned = RunPair(source, target, 0.0, &o);
  EXPECT_EQ(aligned.last.feature, 0.0);  // the projection's channel stays off
  EXPECT_GT(aligned.last.forward.curvature_alignment, 0.0);
  EXPECT_GT(aligned.last.backward.curvature_alignment, 0.0);
  EXPECT_EQ(plain.last.forward.curvature_alignment, 0.0);
  std::printf("apart %.4f: plain %.4f, aligned %.4f; curvature error %.4f -> %.4f\n", apart,
              plain.apex_distance, aligned.apex_distance, plain.curvature_error,
              aligned.curvature_error);
  EXPECT_LT(aligned.apex_distance, 0.25 * apart)
      << "aligned " << aligned.apex_distance << ", plain " << plain.apex_distance;
  EXPECT_LT(aligned.curvature_error, 0.5 * plain.curvature_error);
  // The deformed source itself moved: its apex lies near the target's apex.
  const Eigen::RowVector3d moved = aligned.state.Y.row(Apex(source));
  EXPECT_LT((moved - target.V().row(Apex(target))).norm(), 0.25 * apart);

  // Weight 0 with another radius: the plain run, bit for bit, and no features computed.
  MatcherOptions zero = Options(0.0);
  zero.curvature_alignment_radius = 3.0;
  const Result same = RunPair(source, target, 0.0, &zero);
  ASSERT_EQ(same.state.Y, plain.state.Y);
  ASSERT_EQ(same.state.Ytilde, plain.state.Ytilde);
  for (int i = 0; i < plain.state.P.size(); ++i) {
    ASSERT_EQ(same.state.P[i].face, plain.state.P[i].face);
    ASSERT_EQ(same.state.P[i].bary, plain.state.P[i].bary);
  }
  for (double bad : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    MatcherOptions b = Options(0.0);
    b.curvature_alignment_weight = bad;
    EXPECT_THROW(Matcher(source, target, b), InputError) << bad;
  }
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    MatcherOptions b = Options(0.0);
    b.curvature_alignment_weight = 1e-3;
    b.curvature_alignment_radius = bad;
    EXPECT_THROW(Matcher(source, target, b), InputError) << bad;
  }
}

// An isolated spike of the target (one vertex raised a third of an edge above a flat sheet: |H|
// far above the 99th percentile) holds the row mapped onto it: the plain projection of a deformed
// source lying on the target keeps it on the tip. With the feature clamped at the 99th percentile
// (the default) the alignment sees a flat top there (no gradient, no term); unclamped
// (curvature_feature_quantile 1, as configs/fast/nonisometric.yaml) its clamped slide moves the
// row off the tip (barycentric weight on it 0.99 -> 0.43, curvature error 0.648 -> 0.206) and the
// run stays finite (SHREC'07 glasses 43 -> 41, docs/nonisometric.md).
TEST(CurvatureFeature, UnclampedAlignmentMovesRowsOffAnIsolatedSpike) {
  const TriangleMesh source = MakeGrid(24, 24);
  Vertices V = source.V();
  const int tip = testing::NearestVertex(V, Eigen::RowVector3d(0.5, 0.5, 0.0));
  V(tip, 2) = 1.0 / (3 * 24);
  const TriangleMesh target = source.WithVertices(V);
  auto run = [&](double quantile) {
    MatcherOptions o = Options(0.0);
    o.curvature_alignment_weight = 1e-3;
    o.curvature_feature_quantile = quantile;
    return RunPair(source, target, 0.0, &o);
  };
  const Result clamped = run(0.99), unclamped = run(1.0);
  // How far the tip's own row ended from the tip vertex (barycentric weight left on it).
  auto on_tip = [&](const Result& r) {
    const SurfacePoint& p = r.state.P[tip];
    double weight = 0.0;
    for (int k = 0; k < 3; ++k)
      if (target.F()(p.face, k) == tip) weight = p.bary[k];
    return weight;
  };
  std::printf("weight on the tip: clamped %.3f, unclamped %.3f; curvature error %.4f -> %.4f\n",
              on_tip(clamped), on_tip(unclamped), clamped.curvature_error,
              unclamped.curvature_error);
  EXPECT_GT(on_tip(clamped), 0.9);
  EXPECT_LT(on_tip(unclamped), 0.6);
  EXPECT_LT(unclamped.curvature_error, 0.8 * clamped.curvature_error);
  EXPECT_TRUE(unclamped.state.Y.allFinite());
  EXPECT_TRUE(unclamped.state.Ytilde.allFinite());
}

// MatcherOptions::curvature_feature_late_from: the features switch to the late rounds at that
// outer iteration. Until then the run is the one with the early rounds throughout, bit for bit;
// from then on it differs; switching at iteration 0 is the run with the late rounds throughout;
// a run restored from a checkpoint past the switch continues with the late features.
TEST(CurvatureFeature, LateFeatureSwitchesItsSmoothingAtItsIteration) {
  const TriangleMesh source = BumpSheet(0.45), target = BumpSheet(0.55);
  const SurfaceMap P0 = IdentityMap(source, target), Q0 = IdentityMap(target, source);
  auto options = [](int smoothing, int late_from, int late_smoothing) {
    MatcherOptions o = Options(0.0);
    o.curvature_alignment_weight = 1e-3;
    o.curvature_feature_smoothing = smoothing;
    o.curvature_feature_late_from = late_from;
    o.curvature_feature_late_smoothing = late_smoothing;
    return o;
  };
  // The totals per iteration and the final state; `stop_at` ≥ 0: also the state after that many.
  struct Run {
    std::vector<double> totals;
    MatchState state, checkpoint;
  };
  auto run = [&](const MatcherOptions& o, int stop_at = -1) {
    Matcher matcher(source, target, o);
    matcher.Initialize(P0, Q0);
    Run r;
    while (!matcher.Done()) {
      r.totals.push_back(matcher.Iterate().total);
      if (static_cast<int>(r.totals.size()) == stop_at) r.checkpoint = matcher.state();
    }
    r.state = matcher.state();
    return r;
  };
  const Run early = run(options(0, -1, 0)), late = run(options(3, -1, 0));
  const Run switched = run(options(0, 6, 3), 8), at_start = run(options(0, 0, 3));
  ASSERT_EQ(early.totals.size(), 12u);
  ASSERT_EQ(switched.totals.size(), 12u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(switched.totals[k], early.totals[k]) << k;
  EXPECT_NE(switched.totals[6], early.totals[6]);
  EXPECT_NE(switched.state.Y, early.state.Y);
  EXPECT_NE(late.state.Y, early.state.Y);
  EXPECT_EQ(at_start.totals, late.totals);
  EXPECT_EQ(at_start.state.Y, late.state.Y);

  // Restored after iteration 8 (past the switch), a fresh matcher ends where `switched` did.
  Matcher resumed(source, target, options(0, 6, 3));
  resumed.Initialize(P0, Q0);
  resumed.Restore(switched.checkpoint);
  std::vector<double> rest;
  while (!resumed.Done()) rest.push_back(resumed.Iterate().total);
  ASSERT_EQ(rest.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(rest[k], switched.totals[8 + k]) << k;
  EXPECT_EQ(resumed.state().Y, switched.state.Y);

  MatcherOptions bad = options(0, 6, -1);
  EXPECT_THROW(Matcher(source, target, bad), InputError);
}

}  // namespace
}  // namespace libmatch
