#include "libmatch/driver/config.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "libmatch/driver/schedule.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

std::string Write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Schedule, LinearRampThenConstant) {
  const Schedule s = Schedule::Linear(1e3, 2e5, 200);
  EXPECT_DOUBLE_EQ(s(0), 1e3);
  EXPECT_DOUBLE_EQ(s(199), 2e5);
  EXPECT_DOUBLE_EQ(s(250), 2e5);
  EXPECT_NEAR(s(100), 1e3 + (2e5 - 1e3) * 100.0 / 199.0, 1e-9);
  EXPECT_FALSE(s.Finished(198));
  EXPECT_TRUE(s.Finished(199));
  const Schedule g{Schedule::Kind::kGeometric, 1.0, 100.0, 3};
  EXPECT_DOUBLE_EQ(g(1), 10.0);
  EXPECT_DOUBLE_EQ(Schedule::Constant(7)(1000), 7.0);
}

TEST(Schedule, DelayedRampHoldsStartUntilFrom) {
  const Schedule s = Schedule::Linear(1.0, 5.0, 5, 10);  // 1 until index 10, 5 from index 14 on
  EXPECT_DOUBLE_EQ(s(0), 1.0);
  EXPECT_DOUBLE_EQ(s(10), 1.0);
  EXPECT_DOUBLE_EQ(s(12), 3.0);
  EXPECT_DOUBLE_EQ(s(14), 5.0);
  EXPECT_FALSE(s.Finished(13));
  EXPECT_TRUE(s.Finished(14));
  const Schedule step = Schedule::Linear(1.0, 5.0, 1, 30);  // a step: 1 before index 30, then 5
  EXPECT_DOUBLE_EQ(step(29), 1.0);
  EXPECT_DOUBLE_EQ(step(30), 5.0);
  EXPECT_FALSE(step.Finished(29));
  EXPECT_TRUE(step.Finished(30));
}

TEST(Config, DefaultsAndRelativePaths) {
  const std::string dir = testing::MakeTempDir("config_defaults");
  const std::string path = Write(dir, "c.yaml", "source: meshes/a.off\ntarget: /abs/b.off\n");
  const MatchConfig c = LoadMatchConfig(path);
  EXPECT_EQ(c.source, dir + "/meshes/a.off");
  EXPECT_EQ(c.target, "/abs/b.off");
  EXPECT_EQ(c.model, MatchModel::kBijective);
  EXPECT_EQ(c.max_iterations, 300);
  EXPECT_DOUBLE_EQ(c.beta(0), 1e3);
  EXPECT_DOUBLE_EQ(c.beta(199), 2e5);
  EXPECT_DOUBLE_EQ(c.elastic.alpha, 20.0);
  // Relative to the working directory, and kept absolute so that the saved config reruns anywhere.
  EXPECT_EQ(c.output_directory, (std::filesystem::current_path() / "out/c").string());
}

TEST(Config, OverrideErrorsNameTheOptionNotTheFile) {
  const std::string dir = testing::MakeTempDir("config_set_blame");
  const std::string path = Write(dir, "c.yaml", "source: a.off\ntarget: b.off\n");
  EXPECT_EQ(ErrorOf([&] {
              LoadMatchConfig(path, {"energy.alpha=heavy"});
            }).rfind("--set energy.alpha=heavy: ", 0),
            0u);
  EXPECT_EQ(
      ErrorOf([&] {
        LoadMatchConfig(path, {"schedule.beta={kind: linear, iterations: 0}"});
      }).rfind("--set schedule.beta={kind: linear, iterations: 0}: schedule.beta.iterations", 0),
      0u);
  EXPECT_EQ(ErrorOf([&] {
              LoadMatchConfig(path, {"energy.alfa=1"});
            }).rfind("--set energy.alfa=1: unknown key", 0),
            0u);
  EXPECT_NE(ErrorOf([&] { LoadMatchConfig(path, {"energy..alpha=1"}); }).find("empty name"),
            std::string::npos);
  // The file's own errors still name the file and line.
  const std::string bad =
      Write(dir, "b.yaml", "source: a.off\ntarget: b.off\nenergy: {alpha: heavy}\n");
  EXPECT_EQ(
      ErrorOf([&] { LoadMatchConfig(bad, {"threads=1"}); }).rfind(bad + ":3: energy.alpha", 0), 0u);
}

TEST(Config, RepeatedKeysAndOutOfRangeNumbersAreRefused) {
  const std::string dir = testing::MakeTempDir("config_garbage");
  const std::string dup =
      Write(dir, "d.yaml", "source: a.off\ntarget: b.off\nenergy:\n  eta: 1\n  eta: 2\n");
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(dup);
            }).find("d.yaml:5: energy.eta is given twice (first on line 4)"),
            std::string::npos);
  const std::string path = Write(dir, "c.yaml", "source: a.off\ntarget: b.off\n");
  for (const char* o :
       {"threads=99999999999", "iterations.max=99999999999", "iterations.max=-1",
        "output.checkpoint_interval=-1", "energy.alpha=1e999", "energy.alpha=nan", "energy.mu=.inf",
        "initial_map.spectral.fmap_size=99999999999", "initial_map.landmark_lines=[0, -1]",
        "initial_map.landmark_lines=[99999999999]", "iterations.patience=0", "threads=1.5",
        "initial_map.hot.protrusion_prominence=0", "initial_map.hot.protrusion_cones=maybe",
        "initial_map.hot.protrusion_guide=maybe", "initial_map.hot.protrusion_guide_distance=0"})
    EXPECT_EQ(
        ErrorOf([&] { LoadMatchConfig(path, {o}); }).rfind(std::string("--set ") + o + ": ", 0), 0u)
        << o;
}

TEST(Config, ProtrusionGuideFieldsReachTheOptions) {
  const std::string dir = testing::MakeTempDir("config_protrusion_guide");
  const std::string path = Write(dir, "c.yaml", "source: a.off\ntarget: b.off\n");
  EXPECT_TRUE(LoadMatchConfig(path).initial_map.protrusion_cones.spectral_guide);
  const MatchConfig c = LoadMatchConfig(path, {"initial_map.hot.protrusion_guide=false",
                                               "initial_map.hot.protrusion_guide_distance=0.05"});
  EXPECT_FALSE(c.initial_map.protrusion_cones.spectral_guide);
  EXPECT_EQ(c.initial_map.protrusion_cones.max_guide_distance, 0.05);
}

TEST(Config, FilePathsAreKeptAbsolute) {
  const std::string dir = testing::MakeTempDir("config_absolute");
  const std::string path =
      Write(dir, "c.yaml",
            "source: a.off\ntarget: sub/../b.off\ninitial_map: {landmarks: l.txt}\n"
            "ground_truth: {type: v2v, source: gt.txt}\n");
  const MatchConfig c = LoadMatchConfig(path);
  for (const std::string* p :
       {&c.source, &c.target, &c.initial_map.landmarks, &c.ground_truth.source})
    EXPECT_TRUE(std::filesystem::path(*p).is_absolute()) << *p;
  EXPECT_EQ(c.target, (std::filesystem::absolute(dir) / "b.off").lexically_normal().string());
  EXPECT_TRUE(c.initial_map.file.empty());  // empty stays empty
}

TEST(Config, UnknownKeyNamesKeyFileAndLine) {
  const std::string dir = testing::MakeTempDir("config_unknown");
  const std::string path =
      Write(dir, "typo.yaml", "source: a.off\ntarget: b.off\nenergy:\n  alhpa: 3\n");
  const std::string msg = ErrorOf([&] { LoadMatchConfig(path); });
  EXPECT_NE(msg.find("typo.yaml:4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'energy.alhpa'"), std::string::npos) << msg;
}

TEST(Config, WrongTypeNamesKey) {
  const std::string dir = testing::MakeTempDir("config_type");
  const std::string path =
      Write(dir, "t.yaml", "source: a.off\ntarget: b.off\niterations:\n  max: lots\n");
  const std::string msg = ErrorOf([&] { LoadMatchConfig(path); });
  EXPECT_NE(msg.find("t.yaml:4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("iterations.max"), std::string::npos) << msg;
  EXPECT_NE(msg.find("an integer"), std::string::npos) << msg;
  const std::string bad_choice =
      Write(dir, "m.yaml", "source: a.off\ntarget: b.off\nmodel: surjective\n");
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(bad_choice);
            }).find("model must be one of injective, bijective"),
            std::string::npos);
  const std::string negative =
      Write(dir, "n.yaml", "source: a.off\ntarget: b.off\nenergy: {eta: -1}\n");
  EXPECT_NE(ErrorOf([&] { LoadMatchConfig(negative); }).find("energy.eta"), std::string::npos);
  const std::string missing = Write(dir, "s.yaml", "target: b.off\n");
  EXPECT_NE(ErrorOf([&] { LoadMatchConfig(missing); }).find("'source'"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { LoadMatchConfig(dir + "/nothere.yaml"); }).find("cannot open"),
            std::string::npos);
}

TEST(Config, OverridesApplyAndAreChecked) {
  const std::string dir = testing::MakeTempDir("config_set");
  const std::string path =
      Write(dir, "c.yaml", "source: a.off\ntarget: b.off\nenergy: {eta: 0.5}\n");
  const MatchConfig c =
      LoadMatchConfig(path, {"energy.eta=0.25", "iterations.max=7", "model=injective",
                             "schedule.beta={kind: constant, value: 5}"});
  EXPECT_DOUBLE_EQ(c.elastic.eta, 0.25);
  EXPECT_EQ(c.max_iterations, 7);
  EXPECT_EQ(c.model, MatchModel::kInjective);
  EXPECT_DOUBLE_EQ(c.beta(100), 5.0);
  EXPECT_TRUE(c.reorder_meshes);
  const MatchConfig as_given = LoadMatchConfig(path, {"solver.reorder_meshes=false"});
  EXPECT_FALSE(as_given.reorder_meshes);
  EXPECT_FALSE(c.projection_guard);  // off by default, like the fold guard
  EXPECT_FALSE(c.fold_guard);
  const MatchConfig guarded = LoadMatchConfig(path, {"iterations.projection_guard=true"});
  EXPECT_TRUE(guarded.projection_guard);
  EXPECT_FALSE(guarded.fold_guard);
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(path, {"iterations.projection_guard=maybe"});
            }).find("iterations.projection_guard"),
            std::string::npos);
  EXPECT_EQ(c.projection_guard_halvings, 0);  // reset at once, as before halving
  EXPECT_EQ(
      LoadMatchConfig(path, {"iterations.projection_guard_halvings=5"}).projection_guard_halvings,
      5);
  for (const char* bad : {"-1", "31", "two", "2.5"}) {
    const std::string error = ErrorOf([&] {
      LoadMatchConfig(path, {std::string("iterations.projection_guard_halvings=") + bad});
    });
    EXPECT_NE(error.find("iterations.projection_guard_halvings"), std::string::npos) << bad;
    EXPECT_NE(error.find("in [0, 30]"), std::string::npos) << error;
  }
  EXPECT_NE(ErrorOf([&] { LoadMatchConfig(path, {"energy.etta=1"}); }).find("energy.etta"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] { LoadMatchConfig(path, {"noequals"}); }).find("key.path=value"),
            std::string::npos);
}

TEST(Config, CurvatureFeatureIsOffByDefaultAndChecked) {
  const std::string dir = testing::MakeTempDir("config_curvature_feature");
  const std::string path = Write(dir, "c.yaml", "source: a.off\ntarget: b.off\n");
  const MatchConfig c = LoadMatchConfig(path);
  EXPECT_EQ(c.curvature_feature_weight, 0.0);
  EXPECT_EQ(c.curvature_feature_estimator, CurvatureEstimator::kCotangent);
  const MatchConfig on = LoadMatchConfig(
      path, {"energy.curvature_feature_weight=0.001", "energy.curvature_feature_estimator=robust"});
  EXPECT_DOUBLE_EQ(on.curvature_feature_weight, 0.001);
  EXPECT_EQ(on.curvature_feature_estimator, CurvatureEstimator::kRobust);
  // It reads back from the resolved config (into MatcherOptions: curvature_feature_test.cc).
  const MatchConfig back = LoadMatchConfig(Write(dir, "resolved.yaml", ConfigToYaml(on)));
  EXPECT_DOUBLE_EQ(back.curvature_feature_weight, 0.001);
  EXPECT_EQ(back.curvature_feature_estimator, CurvatureEstimator::kRobust);
  for (const char* bad :
       {"energy.curvature_feature_weight=-0.1", "energy.curvature_feature_weight=nan",
        "energy.curvature_feature_weight=.inf", "energy.curvature_feature_weight=heavy"}) {
    const std::string error = ErrorOf([&] { LoadMatchConfig(path, {bad}); });
    EXPECT_EQ(error.rfind(std::string("--set ") + bad + ": energy.curvature_feature_weight", 0), 0u)
        << error;
  }
  EXPECT_DOUBLE_EQ(c.curvature_feature_quantile, 0.99);
  EXPECT_DOUBLE_EQ(
      LoadMatchConfig(path, {"energy.curvature_feature_quantile=1"}).curvature_feature_quantile,
      1.0);
  for (const char* bad : {"0", "1.01", "-0.5", "nan", "most"}) {
    const std::string error = ErrorOf(
        [&] { LoadMatchConfig(path, {std::string("energy.curvature_feature_quantile=") + bad}); });
    EXPECT_NE(error.find("energy.curvature_feature_quantile must be a number in (0, 1]"),
              std::string::npos)
        << error;
  }
  EXPECT_EQ(c.curvature_feature_smoothing, 0);
  EXPECT_FALSE(c.curvature_feature_fade);
  EXPECT_TRUE(LoadMatchConfig(path, {"energy.curvature_feature_fade=true"}).curvature_feature_fade);
  EXPECT_EQ(
      LoadMatchConfig(path, {"energy.curvature_feature_smoothing=5"}).curvature_feature_smoothing,
      5);
  for (const char* bad : {"-1", "2.5", "many"})
    EXPECT_NE(ErrorOf([&] {
                LoadMatchConfig(path, {std::string("energy.curvature_feature_smoothing=") + bad});
              }).find("energy.curvature_feature_smoothing"),
              std::string::npos)
        << bad;
  const std::string error =
      ErrorOf([&] { LoadMatchConfig(path, {"energy.curvature_feature_estimator=kslns"}); });
  EXPECT_NE(error.find("cotangent, robust"), std::string::npos) << error;
}

TEST(Config, CurvatureAlignmentIsOffByDefaultAndChecked) {
  const std::string dir = testing::MakeTempDir("config_curvature_alignment");
  const std::string path = Write(dir, "c.yaml", "source: a.off\ntarget: b.off\n");
  const MatchConfig c = LoadMatchConfig(path);
  EXPECT_EQ(c.curvature_alignment_weight, 0.0);
  EXPECT_EQ(c.curvature_alignment_radius, 2.0);
  const MatchConfig on = LoadMatchConfig(
      path, {"energy.curvature_alignment_weight=3e-5", "energy.curvature_alignment_radius=1.5"});
  EXPECT_DOUBLE_EQ(on.curvature_alignment_weight, 3e-5);
  EXPECT_DOUBLE_EQ(on.curvature_alignment_radius, 1.5);
  const MatchConfig back = LoadMatchConfig(Write(dir, "resolved.yaml", ConfigToYaml(on)));
  EXPECT_DOUBLE_EQ(back.curvature_alignment_weight, 3e-5);
  EXPECT_DOUBLE_EQ(back.curvature_alignment_radius, 1.5);
  for (const char* bad :
       {"energy.curvature_alignment_weight=-1e-5", "energy.curvature_alignment_weight=nan",
        "energy.curvature_alignment_weight=.inf", "energy.curvature_alignment_weight=strong",
        "energy.curvature_alignment_radius=0", "energy.curvature_alignment_radius=-1",
        "energy.curvature_alignment_radius=.nan", "energy.curvature_alignment_radius=wide"}) {
    const std::string error = ErrorOf([&] { LoadMatchConfig(path, {bad}); });
    const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
    EXPECT_EQ(error.rfind(std::string("--set ") + bad + ": " + key, 0), 0u) << error;
  }
}

TEST(Config, ResolvedYamlReadsBackIdentically) {
  const std::string dir = testing::MakeTempDir("config_yaml");
  const std::string path = Write(
      dir, "c.yaml",
      "source: a.off\ntarget: b.off\nmodel: injective\n"
      "schedule: {beta: {kind: geometric, start: 10, end: 1000, iterations: 5}}\n"
      "initial_map: {landmark_lines: [0, 800], spectral: {zoomout_end: 150, zoomout_step: 2}}\n");
  const MatchConfig c = LoadMatchConfig(path);
  const std::string yaml = ConfigToYaml(c);
  const std::string again = Write(dir, "resolved.yaml", yaml);
  const MatchConfig d = LoadMatchConfig(again);
  EXPECT_EQ(ConfigToYaml(d), yaml);
  EXPECT_EQ(d.initial_map.landmark_lines, (std::vector<int>{0, 800}));
  EXPECT_EQ(d.initial_map.spectral.zoomout_end, 150);
  EXPECT_EQ(d.initial_map.spectral.zoomout_step, 2);
  EXPECT_EQ(d.initial_map.spectral.num_eigs_fmap, SpectralInitOptions().num_eigs_fmap);
  EXPECT_DOUBLE_EQ(d.beta(2), 100.0);
}

TEST(Config, SolverFinalStage) {
  const std::string dir = testing::MakeTempDir("config_solver_stage");
  const std::string path = Write(dir, "c.yaml",
                                 "source: a.off\ntarget: b.off\nsolver:\n  linear_solver: cg\n"
                                 "  final_stage: {from: 30, lm_max_iterations: 10}\n");
  const MatchConfig c = LoadMatchConfig(path);
  EXPECT_EQ(c.solver_final_stage.from, 30);
  EXPECT_EQ(c.solver_final_stage.lm_max_iterations, 10);
  EXPECT_EQ(c.solver_final_stage.linear_solver, StepSolverOptions::LinearSolver::kSparseCholesky);
  EXPECT_EQ(c.solver.linear_solver, StepSolverOptions::LinearSolver::kConjugateGradients);
  EXPECT_EQ(LoadMatchConfig(Write(dir, "resolved.yaml", ConfigToYaml(c))).solver_final_stage.from,
            30);
  EXPECT_EQ(MatchConfig().solver_final_stage.from, -1);  // off by default
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(path, {"solver.final_stage.from=-2"});
            }).find("solver.final_stage.from"),
            std::string::npos);
}

TEST(Config, ScheduleFromDelaysTheRampAndReadsBack) {
  const std::string dir = testing::MakeTempDir("config_schedule_from");
  const std::string path = Write(dir, "c.yaml",
                                 "source: a.off\ntarget: b.off\nschedule:\n  eta: {kind: linear, "
                                 "start: 0.001, end: 0.01, iterations: 1, from: 30}\n");
  const MatchConfig c = LoadMatchConfig(path);
  EXPECT_DOUBLE_EQ(c.eta(29), 0.001);
  EXPECT_DOUBLE_EQ(c.eta(30), 0.01);
  const MatchConfig d = LoadMatchConfig(Write(dir, "resolved.yaml", ConfigToYaml(c)));
  EXPECT_EQ(d.eta.from, 30);
  EXPECT_DOUBLE_EQ(d.eta(29), 0.001);
  // Without `from` the saved config has no such key (configs of earlier versions read the same).
  const std::string yaml = ConfigToYaml(LoadMatchConfig(path, {"schedule.eta.from=0"}));
  const size_t eta = yaml.find("\n  eta:\n");
  ASSERT_NE(eta, std::string::npos);
  EXPECT_GT(yaml.find("from:", eta), yaml.find("\niterations:", eta));
  EXPECT_EQ(ErrorOf([&] {
              LoadMatchConfig(path, {"schedule.eta.from=-1"});
            }).rfind("--set schedule.eta.from=-1: schedule.eta.from must be an integer ≥ 0", 0),
            0u);
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(path, {"schedule.gamma={kind: constant, value: 1, from: 3}"});
            }).find("is not a field of a constant schedule"),
            std::string::npos);
}

TEST(Config, SpectralSizesAreChecked) {
  const std::string dir = testing::MakeTempDir("config_spectral");
  const std::string path = Write(dir, "c.yaml", "source: a.off\ntarget: b.off\n");
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(path, {"initial_map.spectral.zoomout_end=10"});
            }).find("initial_map.spectral"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(path, {"initial_map.spectral.zoomout_start=50"});
            }).find("zoomout_start <= fmap_size"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(path, {"initial_map.spectral.zoomout_step=x"});
            }).find("initial_map.spectral.zoomout_step"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(path, {"initial_map.spectral.zoom=1"});
            }).find("initial_map.spectral.zoom"),
            std::string::npos);
  EXPECT_EQ(LoadMatchConfig(path, {"initial_map.spectral.fmap_size=50"})
                .initial_map.spectral.num_eigs_fmap,
            50);
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(path, {"initial_map.spectral.landmark_guidance=auto"});
            }).find("none, moderate, strong, select"),
            std::string::npos);
  EXPECT_EQ(LoadMatchConfig(path, {"initial_map.spectral.landmark_guidance=select"})
                .initial_map.landmark_guidance,
            "select");
  EXPECT_EQ(LoadMatchConfig(path, {"initial_map.method=hot"}).initial_map.method, "hot");
  EXPECT_EQ(LoadMatchConfig(path, {"initial_map.method=hot_zoomout"}).initial_map.method,
            "hot_zoomout");
  EXPECT_NE(ErrorOf([&] {
              LoadMatchConfig(path, {"initial_map.method=hot-zoomout"});
            }).find("hot_zoomout"),
            std::string::npos)
      << "the error lists the choices";
}

TEST(Config, OrientationWeightIsReadAndChecked) {
  const std::string dir = testing::MakeTempDir("config_orientation");
  const std::string path = Write(dir, "c.yaml", "source: a.off\ntarget: b.off\n");
  EXPECT_EQ(LoadMatchConfig(path).initial_map.spectral.fmap.orientation_weight, 0.0);
  EXPECT_EQ(LoadMatchConfig(path, {"initial_map.spectral.orientation_weight=0.5"})
                .initial_map.spectral.fmap.orientation_weight,
            0.5);
  for (const char* o :
       {"initial_map.spectral.orientation_weight=-1", "initial_map.spectral.orientation_weight=nan",
        "initial_map.spectral.orientation_weight=.inf",
        "initial_map.spectral.orientation_weight=strong"})
    EXPECT_NE(ErrorOf([&] {
                LoadMatchConfig(path, {o});
              }).find("initial_map.spectral.orientation_weight"),
              std::string::npos)
        << o;
}

// Every field the resolved config contains is documented in the reference text.
TEST(Config, ReferenceDocumentsEveryField) {
  const std::string dir = testing::MakeTempDir("config_doc");
  const MatchConfig c = LoadMatchConfig(Write(dir, "c.yaml", "source: a.off\ntarget: b.off\n"));
  const YAML::Node root = YAML::Load(ConfigToYaml(c));
  const std::string doc = ConfigReference();
  std::function<void(const YAML::Node&, const std::string&)> visit =
      [&](const YAML::Node& n, const std::string& prefix) {
        for (const auto& kv : n) {
          const std::string key = prefix + kv.first.as<std::string>();
          if (kv.second.IsMap() && prefix != "schedule.") {
            visit(kv.second, key + ".");
          } else {
            const std::string leaf = kv.first.as<std::string>();
            EXPECT_TRUE(doc.find(key) != std::string::npos || doc.find(leaf) != std::string::npos)
                << key << " is not documented";
          }
        }
      };
  visit(root, "");
}

}  // namespace
}  // namespace libmatch

namespace libmatch {
namespace {

// Every shipped config parses; where the shared data is present, the files it names exist.
TEST(Config, ShippedConfigsParse) {
  namespace fs = std::filesystem;
  const bool have_data = !testing::SharedDataDir().empty();
  int count = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(std::string(LIBMATCH_SOURCE_DIR) + "/configs")) {
    if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "manifests")
      continue;
    ++count;
    const MatchConfig c = LoadMatchConfig(entry.path().string());
    const bool bundled = c.source.find("shared/data") == std::string::npos;
    if (bundled || have_data) {
      EXPECT_TRUE(fs::exists(c.source)) << entry.path() << ": " << c.source;
      EXPECT_TRUE(fs::exists(c.target)) << entry.path() << ": " << c.target;
    }
  }
  EXPECT_GE(count, 10);
}

}  // namespace
}  // namespace libmatch

namespace libmatch {
namespace {

// The README's configuration reference is the program's own (so the README stays true).
TEST(Config, ReadmeCarriesTheReference) {
  std::ifstream in(std::string(LIBMATCH_SOURCE_DIR) + "/README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string reference = ConfigReference();
  while (!reference.empty() && reference.back() == '\n') reference.pop_back();
  EXPECT_NE(readme.find(reference), std::string::npos)
      << "README.md's configuration reference differs from ConfigReference(); paste `match "
         "--help`'s";
}

}  // namespace
}  // namespace libmatch
