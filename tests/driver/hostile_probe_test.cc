// The defects a hostile probe of every program found (issue 18), one test each: numbers out of
// range are refused (never wrapped), outputs are atomic and checked before work starts, a refused
// run leaves an existing result folder alone, signals leave a checkpoint, and the failed-step rule
// ends a run with exit code 3.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "libmatch/driver/config.h"
#include "libmatch/driver/match_pipeline.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

namespace fs = std::filesystem;

const std::string kBin = std::string(LIBMATCH_BINARY_DIR) + "/bin/";

struct Shell {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

Shell RunShell(const std::string& command) {
  Shell r;
  FILE* pipe = popen(("(" + command + ") 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// Two small spheres (42 vertices): a match of a few iterations takes well under a second.
struct TinyMatch {
  explicit TinyMatch(const std::string& tag) : dir(testing::MakeTempDir(tag)) {
    const TriangleMesh a = MakeIcosphere(1);
    Vertices V = a.V();
    V.col(0) *= 1.2;
    WriteMesh(dir + "/source.off", a.V(), a.F());
    WriteMesh(dir + "/target.off", V, a.F());
    config = dir + "/c.yaml";
    Write(config,
          "source: source.off\ntarget: target.off\nthreads: 1\niterations: {max: 3}\n"
          "output: {panel: false, progress: false, checkpoint_interval: 1}\n");
  }
  Shell Match(const std::string& args) const {
    return RunShell(kBin + "match --config " + config + " " + args);
  }
  std::string dir, config;
};

// ---- 1. init-map: unwritable outputs are refused before any work, never half written.
TEST(HostileProbe, InitMapRefusesUnwritableOutputsUpFront) {
  const TinyMatch t("probe_init_map");
  const std::string common = kBin + "init-map --source " + t.dir + "/source.off --target " + t.dir +
                             "/target.off --method nearest --alignment none";
  Shell r = RunShell(common + " --output /proc/x.txt");
  EXPECT_EQ(r.exit_code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("/proc/x.txt: cannot write"), std::string::npos) << r.output;

  fs::create_directories(t.dir + "/adir");
  r = RunShell(common + " --output " + t.dir + "/adir");
  EXPECT_EQ(r.exit_code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("is a directory"), std::string::npos) << r.output;
  for (const auto& e : fs::directory_iterator(t.dir))
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();

  // A failing reverse output: the forward map is not written either.
  r = RunShell(common + " --output " + t.dir + "/forward.txt --reverse-output " + t.dir +
               "/missing/reverse.txt");
  EXPECT_EQ(r.exit_code, kExitBadInput) << r.output;
  EXPECT_FALSE(fs::exists(t.dir + "/forward.txt"));
  r = RunShell(common + " --output " + t.dir + "/forward.txt --reverse-output " + t.dir +
               "/reverse.txt");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(t.dir + "/forward.txt") && fs::exists(t.dir + "/reverse.txt"));

  // 9. Sizes beyond an int are refused, not wrapped to 1215752191.
  for (const char* option :
       {"--fmap-size 99999999999", "--zoomout-step 99999999999", "--zoomout 5:99999999999",
        "--landmark-lines 1,99999999999", "--landmark-distances nan"}) {
    r = RunShell(common + " --output " + t.dir + "/x.txt " + option);
    EXPECT_EQ(r.exit_code, kExitBadInput) << option << "\n" << r.output;
    EXPECT_NE(r.output.find("expected"), std::string::npos) << option << "\n" << r.output;
  }
  // 1-based --vts-lines is gone; its 0-based successor says so.
  r = RunShell(common + " --output " + t.dir + "/x.txt --vts-lines 1,2");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("--landmark-lines, which is 0-based"), std::string::npos) << r.output;
}

// ---- 2. render: sizes and angles are range checked; NaN is not a blank picture.
TEST(HostileProbe, RenderRefusesHugeOrNonFiniteViews) {
  const TinyMatch t("probe_render");
  const std::string common =
      kBin + "render --mesh " + t.dir + "/source.off --output " + t.dir + "/p.png";
  for (const char* option :
       {"--width 100000 --height 100000", "--width 99999999999", "--azimuth 1e999", "--azimuth nan",
        "--elevation inf", "--height 0", "--width 12abc"}) {
    const Shell r = RunShell(common + " " + option);
    EXPECT_EQ(r.exit_code, kExitBadInput) << option << "\n" << r.output;
    EXPECT_FALSE(fs::exists(t.dir + "/p.png")) << option;
  }
  const Shell r = RunShell(common + " --width 64 --height 48 --azimuth 30");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(t.dir + "/p.png"));
}

// ---- 3. evaluate: counts beyond an int are refused.
TEST(HostileProbe, EvaluateRefusesOutOfRangeCounts) {
  const TinyMatch t("probe_evaluate");
  for (const char* option : {"--threads 99999999999", "--skip-landmarks 99999999999", "--threads 0",
                             "--skip-landmarks -1"}) {
    const Shell r = RunShell(kBin + "evaluate --source " + t.dir + "/source.off --target " + t.dir +
                             "/target.off --map m.txt --output " + t.dir + "/e " + option);
    EXPECT_EQ(r.exit_code, kExitBadInput) << option << "\n" << r.output;
    EXPECT_NE(r.output.find("expected an integer"), std::string::npos) << option << "\n"
                                                                       << r.output;
  }
}

// ---- 4. A zero-area face is refused by match as by shell-energy (one rule, named file).
TEST(HostileProbe, MatchRefusesZeroAreaFaces) {
  const TinyMatch t("probe_zero_area");
  const TriangleMesh a = MakeIcosphere(1);
  Vertices V = a.V();
  V.row(a.F()(0, 2)) = 0.5 * (V.row(a.F()(0, 0)) + V.row(a.F()(0, 1)));  // face 0 collinear
  WriteMesh(t.dir + "/source.off", V, a.F());
  for (const std::string& program :
       {kBin + "match --quiet --config " + t.config,
        kBin + "shell-energy " + t.dir + "/source.off " + t.dir + "/source.off"}) {
    const Shell r = RunShell(program);
    EXPECT_EQ(r.exit_code, kExitBadInput) << program << "\n" << r.output;
    EXPECT_NE(r.output.find("source.off: invalid mesh"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("zero-area faces"), std::string::npos) << r.output;
  }
}

// ---- 5. A refused run touches nothing in an existing result folder and creates no folder.
TEST(HostileProbe, RefusedRunLeavesTheOutputFolderAlone) {
  const TinyMatch t("probe_refused");
  fs::create_directories(t.dir + "/old");
  Write(t.dir + "/old/config.yaml", "earlier result\n");
  Write(t.dir + "/old/map.txt", "earlier map\n");
  for (const char* bad :
       {"--set initial_map.method=spectral --set initial_map.landmarks=missing.txt",
        "--set initial_map.method=map_file --set initial_map.file=missing.txt",
        "--set initial_map.method=spectral --set initial_map.source_landmarks=source.off "
        "--set initial_map.target_landmarks=target.off",
        "--set ground_truth.type=v2v --set ground_truth.source=missing.txt", "--resume"}) {
    Shell r = t.Match(std::string(bad) + " --output " + t.dir + "/old");
    EXPECT_EQ(r.exit_code, kExitBadInput) << bad << "\n" << r.output;
    EXPECT_EQ(Read(t.dir + "/old/config.yaml"), "earlier result\n") << bad;
    EXPECT_EQ(Read(t.dir + "/old/map.txt"), "earlier map\n") << bad;
    r = t.Match(std::string(bad) + " --output " + t.dir + "/new");
    EXPECT_EQ(r.exit_code, kExitBadInput) << bad << "\n" << r.output;
    EXPECT_FALSE(fs::exists(t.dir + "/new")) << bad;
  }
  // 10. --resume without a checkpoint is an error, not a silent fresh start.
  const Shell r = t.Match("--resume --output " + t.dir + "/old");
  EXPECT_NE(r.output.find("there is no checkpoint"), std::string::npos) << r.output;
  // A run that starts in a used folder replaces the earlier run's files: no mixture remains.
  const Shell ok = t.Match("--output " + t.dir + "/old");
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(Read(t.dir + "/old/map.txt"), "earlier map\n");
}

// ---- 6. The saved config.yaml reruns from any directory (absolute paths).
TEST(HostileProbe, SavedConfigRerunsFromAnotherDirectory) {
  const TinyMatch t("probe_rerun");
  fs::create_directories(t.dir + "/elsewhere");
  Shell r = RunShell("cd " + t.dir + " && " + kBin + "match --config c.yaml --output out");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string saved = Read(t.dir + "/out/config.yaml");
  EXPECT_NE(saved.find("source: " + fs::canonical(t.dir).string() + "/source.off"),
            std::string::npos)
      << saved;
  r = RunShell("cd " + t.dir + "/elsewhere && " + kBin +
               "match --config ../out/config.yaml --output again");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(t.dir + "/elsewhere/again/map.txt"));
}

// ---- 7 and 9. --set errors name the option; garbage values and duplicate keys are refused.
TEST(HostileProbe, ConfigGarbageIsRefusedAndBlamedCorrectly) {
  const TinyMatch t("probe_config");
  Shell r = t.Match("--set iterations.max=lots --output " + t.dir + "/o");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("--set iterations.max=lots: iterations.max must be an integer"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("c.yaml:1"), std::string::npos) << r.output;
  r = t.Match("--set output.checkpoint_interval=-1");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("output.checkpoint_interval must be an integer ≥ 0"), std::string::npos)
      << r.output;
  r = t.Match("--set no.such.key=1");
  EXPECT_NE(r.output.find("--set no.such.key=1: unknown key 'no'"), std::string::npos) << r.output;
  r = t.Match("--output ''");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("--output needs a directory name"), std::string::npos) << r.output;
  Write(t.dir + "/dup.yaml",
        "source: source.off\ntarget: target.off\niterations: {max: 3}\niterations: {max: 9}\n");
  r = RunShell(kBin + "match --config " + t.dir + "/dup.yaml");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("dup.yaml:4: iterations is given twice (first on line 3)"),
            std::string::npos)
      << r.output;
}

// ---- 10. A run never overwrites its own inputs.
TEST(HostileProbe, MatchRefusesToOverwriteItsInput) {
  const TinyMatch t("probe_overwrite");
  fs::create_directories(t.dir + "/out");
  WriteMesh(t.dir + "/out/deformed_source.obj", MakeIcosphere(1).V(), MakeIcosphere(1).F());
  const std::string before = Read(t.dir + "/out/deformed_source.obj");
  const Shell r = t.Match("--set source=out/deformed_source.obj --output " + t.dir + "/out");
  EXPECT_EQ(r.exit_code, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("is an output of this run"), std::string::npos) << r.output;
  EXPECT_EQ(Read(t.dir + "/out/deformed_source.obj"), before);
}

// ---- 10. SIGTERM stops after the current iteration with a checkpoint, which --resume continues.
TEST(HostileProbe, SigtermLeavesAResumableCheckpoint) {
  const TinyMatch t("probe_sigterm");
  const std::string out = t.dir + "/out";
  const std::string match =
      kBin + "match --config " + t.config + " --set iterations.max=1000000 " +
      "--set output.checkpoint_interval=100000 --set iterations.relative_tolerance=0 " +
      "--set output.progress=true " + "--output " + out;
  // Wait until the run is iterating (its initial map is written just before), then stop it.
  Shell r = RunShell(match + " & pid=$!; for i in $(seq 200); do [ -f " + out +
                     "/initial_map.txt ] && break; sleep 0.05; done; sleep 0.3; kill -TERM $pid; "
                     "wait $pid; echo rc=$?");
  EXPECT_NE(r.output.find("rc=143"), std::string::npos)
      << r.output;  // ended by the signal, for match-batch
  EXPECT_NE(r.output.find("stopped by signal 15"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(out + "/checkpoint.txt")) << r.output;
  EXPECT_EQ(Read(out + "/checkpoint.txt").rfind("libmatch_checkpoint 2\n", 0), 0u);
  r = RunShell("timeout -s TERM 1 " + match + " --resume");
  EXPECT_NE(r.output.find("resuming from"), std::string::npos) << r.output;
}

// ---- The exit-3 path: repeated (injected) solver failures end the run with exit code 3.
TEST(HostileProbe, RepeatedStepFailuresExitWithCode3) {
  const TinyMatch t("probe_exit3");
  Shell r = RunShell("LIBMATCH_TEST_FAIL_STEPS_FROM=2 " + kBin + "match --config " + t.config +
                     " --set iterations.max=10 --set iterations.max_failed_steps=3 --output " +
                     t.dir + "/out");
  EXPECT_EQ(r.exit_code, kExitSolveFailed) << r.output;
  EXPECT_NE(
      r.output.find("deformation step failed 3 outer iterations in a row (last: injected failure)"),
      std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(t.dir + "/out/summary.json"));
  EXPECT_FALSE(fs::exists(t.dir + "/out/map.txt"));
}

TEST(HostileProbe, FailedStepStreakResetsOnASuccess) {
  const TinyMatch t("probe_streak");
  MatchConfig config =
      LoadMatchConfig(t.config, {"iterations.max=6", "iterations.max_failed_steps=3"});
  config.output_directory = t.dir + "/out";
  RunOptions options;
  options.progress = nullptr;
  // Two failures, a success, two failures: never three in a row.
  options.inject_step_failure = [](int iteration) { return iteration != 3 && iteration != 6; };
  RunSummary s = RunMatch(config, options);
  EXPECT_TRUE(s.finished);
  EXPECT_EQ(s.iterations, 6);
  // Three in a row: SolveError at iteration 3.
  options.inject_step_failure = [](int iteration) { return iteration >= 1; };
  config.output_directory = t.dir + "/out2";
  EXPECT_THROW(RunMatch(config, options), SolveError);
}

}  // namespace
}  // namespace libmatch
