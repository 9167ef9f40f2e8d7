// The Matcher's bookkeeping rules on a tiny pair, in milliseconds: the patience stop, the
// failed-step streak (failures injected through the step observer) and the checkpoint checks.
#include <gtest/gtest.h>

#include <string>

#include "libmatch/driver/checkpoint.h"
#include "libmatch/driver/matcher.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

// A mesh matched to itself from the identity: every term is (numerically) 0.
struct SelfPair {
  TriangleMesh mesh = MakeIcosphere(1);
  SurfaceMap identity = ProjectOnce(mesh.V(), mesh.V(), mesh.F());
};

MatcherOptions Options(int max_iterations) {
  MatcherOptions o;
  o.model = MatchModel::kBijective;
  o.beta = Schedule::Linear(1e3, 2e3, 3);  // final from iteration 2 (0-based) on
  o.gamma = Schedule::Constant(1e3);
  o.eta = Schedule::Constant(0.01);
  o.max_iterations = max_iterations;
  o.patience = 2;
  o.max_failed_steps = 3;
  o.threads = 1;
  o.solver.threads = 1;
  return o;
}

TEST(MatcherRules, PatienceStopsOnceTheSchedulesAreFinal) {
  const SelfPair pair;
  MatcherOptions o = Options(100);
  o.relative_tolerance = 1.5;  // every relative decrease (≤ 1 for energies ≥ 0) counts as small
  Matcher matcher(pair.mesh, pair.mesh, o);
  matcher.Initialize(pair.identity, pair.identity);
  int iterations = 0;
  matcher.Run([&](const IterationRecord& rec, const MatchState&) {
    ++iterations;
    EXPECT_FALSE(rec.rejected) << rec.message;
  });
  // The streak only counts from iteration index 2 on (β final): indices 2 and 3 make a streak of
  // 2 = patience.
  EXPECT_EQ(iterations, 4);
  EXPECT_EQ(matcher.state().small_decrease_streak, 2);
  EXPECT_NE(matcher.StopReason().find("converged"), std::string::npos) << matcher.StopReason();
}

TEST(MatcherRules, PatienceWaitsForTheFinalSolverStage) {
  const SelfPair pair;
  MatcherOptions o = Options(100);
  o.relative_tolerance = 1.5;
  o.solver_final_stage.from = 5;
  Matcher matcher(pair.mesh, pair.mesh, o);
  matcher.Initialize(pair.identity, pair.identity);
  matcher.Run();
  EXPECT_EQ(matcher.state().iteration, 7);  // indices 5 and 6 make the streak
}

TEST(MatcherRules, IterationLimitStopsFirstWhenSmaller) {
  const SelfPair pair;
  Matcher matcher(pair.mesh, pair.mesh, Options(2));
  matcher.Initialize(pair.identity, pair.identity);
  matcher.Run();
  EXPECT_EQ(matcher.state().iteration, 2);
  EXPECT_NE(matcher.StopReason().find("iteration limit"), std::string::npos)
      << matcher.StopReason();
}

TEST(MatcherRules, FailedStepStreakThrowsAndASuccessResetsIt) {
  const SelfPair pair;
  Matcher matcher(pair.mesh, pair.mesh, Options(100));
  matcher.Initialize(pair.identity, pair.identity);
  bool fail = true;
  matcher.SetStepObserver([&](StepReport* report) {
    if (!fail) return;
    report->success = false;
    report->message = "injected failure";
  });
  const IterationRecord first = matcher.Iterate();
  EXPECT_TRUE(first.rejected);
  EXPECT_EQ(first.message, "injected failure");
  EXPECT_TRUE(matcher.Iterate().rejected);
  EXPECT_EQ(matcher.state().failed_step_streak, 2);
  fail = false;
  EXPECT_FALSE(matcher.Iterate().rejected);
  EXPECT_EQ(matcher.state().failed_step_streak, 0);
  fail = true;
  matcher.Iterate();
  matcher.Iterate();
  try {
    matcher.Iterate();  // the third failure in a row = max_failed_steps
    FAIL() << "expected SolveError";
  } catch (const SolveError& e) {
    EXPECT_NE(std::string(e.what()).find("3 outer iterations in a row"), std::string::npos)
        << e.what();
  }
}

TEST(MatcherRules, RejectedStepKeepsItsPreviousPositions) {
  const SelfPair pair;
  MatcherOptions o = Options(100);
  Matcher matcher(pair.mesh, pair.mesh, o);
  SurfaceMap shifted = pair.identity;  // a wrong P, so the Y-step would move Y
  for (int i = 0; i < shifted.size(); ++i)
    shifted[i].face = (shifted[i].face + 1) % pair.mesh.num_faces();
  matcher.Initialize(shifted, pair.identity);
  const Vertices before = matcher.state().Y;
  matcher.SetStepObserver([](StepReport* report) { report->success = false; });
  matcher.Iterate();
  EXPECT_EQ(matcher.state().Y, before);
}

TEST(MatcherRules, CheckpointAndRestoreCheckTheSizes) {
  const SelfPair pair;
  const TriangleMesh other = MakeIcosphere(2);
  Matcher matcher(pair.mesh, pair.mesh, Options(100));
  matcher.Initialize(pair.identity, pair.identity);
  matcher.Iterate();
  const std::string path = testing::MakeTempDir("checkpoint_sizes") + "/checkpoint.txt";
  SaveCheckpoint(path, matcher.state(), 42);
  const int n = pair.mesh.num_vertices(), f = pair.mesh.num_faces();
  const MatchState loaded = LoadCheckpoint(path, 42, n, f, n, f);
  EXPECT_EQ(loaded.iteration, 1);
  EXPECT_EQ(loaded.Y, matcher.state().Y);
  EXPECT_THROW(LoadCheckpoint(path, 42, n + 1, f, n, f), InputError);  // source vertex count
  EXPECT_THROW(LoadCheckpoint(path, 42, n, f, n - 1, f), InputError);  // target vertex count
  EXPECT_THROW(LoadCheckpoint(path, 43, n, f, n, f), InputError);      // another configuration
  Matcher bigger(other, pair.mesh, Options(100));
  EXPECT_THROW(bigger.Restore(loaded), InputError);
  Matcher same(pair.mesh, pair.mesh, Options(100));
  same.Restore(loaded);
  EXPECT_EQ(same.state().iteration, 1);
}

}  // namespace
}  // namespace libmatch
