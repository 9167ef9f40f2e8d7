// Multiscale runs (config multiscale.levels): config keys, per-level schedules and an end-to-end
// coarse-to-fine run of the pipeline on a small pair with ground truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "libmatch/driver/level_config.h"
#include "libmatch/driver/match_pipeline.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/synthetic/deformed_pair.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(MultiscaleConfig, KeysParseResolveAndAreChecked) {
  const std::string dir = testing::MakeTempDir("multiscale_config");
  std::ofstream(dir + "/c.yaml") << "source: a.off\ntarget: b.off\nmultiscale: {levels: [500, "
                                    "2000], iterations: [30, 10, 5]}\n";
  const MatchConfig c = LoadMatchConfig(dir + "/c.yaml");
  EXPECT_EQ(c.multiscale.levels, (std::vector<int>{500, 2000}));
  EXPECT_EQ(c.multiscale.iterations, (std::vector<int>{30, 10, 5}));
  std::ofstream(dir + "/resolved.yaml") << ConfigToYaml(c);
  EXPECT_EQ(LoadMatchConfig(dir + "/resolved.yaml").multiscale.levels, c.multiscale.levels);
  EXPECT_THROW(LoadMatchConfig(dir + "/c.yaml", {"multiscale.levels=[2000, 500]"}), InputError);
  EXPECT_THROW(LoadMatchConfig(dir + "/c.yaml", {"multiscale.iterations=[30, 10]"}), InputError);
  EXPECT_THROW(LoadMatchConfig(dir + "/c.yaml", {"multiscale.iterations=[30, 0, 5]"}), InputError);
  EXPECT_EQ(
      LoadMatchConfig(dir + "/c.yaml", {"multiscale.initial_level=2"}).multiscale.initial_level,
      2);  // the full meshes
  EXPECT_THROW(LoadMatchConfig(dir + "/c.yaml", {"multiscale.initial_level=3"}), InputError);
  EXPECT_THROW(LoadMatchConfig(dir + "/c.yaml", {"multiscale.initial_level=-2"}), InputError);
  EXPECT_EQ(c.multiscale.initial_level, -1);  // default: chosen by size
  EXPECT_EQ(c.multiscale.simplification, CollapseCost::kQuadric);
  EXPECT_EQ(LoadMatchConfig(dir + "/c.yaml", {"multiscale.simplification=edge_length"})
                .multiscale.simplification,
            CollapseCost::kEdgeLength);
  EXPECT_THROW(LoadMatchConfig(dir + "/c.yaml", {"multiscale.simplification=random"}), InputError);
  EXPECT_EQ(c.multiscale.landmark_weight, 100.0);
  EXPECT_EQ(
      LoadMatchConfig(dir + "/c.yaml", {"multiscale.landmark_weight=0"}).multiscale.landmark_weight,
      0.0);
  EXPECT_THROW(LoadMatchConfig(dir + "/c.yaml", {"multiscale.landmark_weight=-1"}), InputError);
  // Absent: a single level, and the resolved config does not mention it.
  std::ofstream(dir + "/plain.yaml") << "source: a.off\ntarget: b.off\n";
  const MatchConfig plain = LoadMatchConfig(dir + "/plain.yaml");
  EXPECT_TRUE(plain.multiscale.levels.empty());
  EXPECT_EQ(ConfigToYaml(plain).find("\nmultiscale:"), std::string::npos);
}

TEST(MultiscaleConfig, CoarsestLevelCompressesTheSchedulesLaterLevelsStartAtTheEnd) {
  MatchConfig c;
  c.beta = Schedule::Linear(1e3, 2e5, 200);
  c.multiscale.levels = {1000};
  c.multiscale.iterations = {30, 12};
  const MatchConfig coarse = LevelConfig(c, 0), fine = LevelConfig(c, 1);
  EXPECT_EQ(coarse.max_iterations, 30);
  EXPECT_DOUBLE_EQ(coarse.beta(0), 1e3);
  EXPECT_DOUBLE_EQ(coarse.beta(19), 2e5);  // reached after 2/3 of the level
  EXPECT_LT(coarse.beta(18), 2e5);
  EXPECT_EQ(fine.max_iterations, 12);
  EXPECT_DOUBLE_EQ(fine.beta(0), 2e5);
  EXPECT_TRUE(fine.beta.Finished(0));
  c.multiscale.iterations.clear();
  EXPECT_EQ(LevelConfig(c, 0).max_iterations, 40);
  EXPECT_EQ(LevelConfig(c, 1).max_iterations, 10);
}

TEST(MultiscaleConfig, CompressionKeepsADelayedRampLate) {
  MatchConfig c;
  c.eta = Schedule::Linear(0.001, 0.01, 10, 30);  // final from index 39 of a 60-iteration run
  c.multiscale.levels = {1000};
  c.multiscale.iterations = {30, 12};
  const Schedule coarse = LevelConfig(c, 0).eta;  // within the first 20 iterations
  EXPECT_EQ(coarse.from, 15);
  EXPECT_EQ(coarse.ramp_iterations, 5);
  EXPECT_DOUBLE_EQ(coarse(14), 0.001);
  EXPECT_DOUBLE_EQ(coarse(19), 0.01);
  EXPECT_DOUBLE_EQ(LevelConfig(c, 1).eta(0), 0.01);
  c.solver_final_stage.from = 30;
  EXPECT_EQ(LevelConfig(c, 0).solver_final_stage.from, 20);
  EXPECT_EQ(LevelConfig(c, 1).solver_final_stage.from, 0);
  c.solver_final_stage.from = -1;
  EXPECT_EQ(LevelConfig(c, 1).solver_final_stage.from, -1);
}

TEST(MultiscaleConfig, CoarserLevelsAnchorTheLandmarksTheFullMeshesAsConfigured) {
  MatchConfig c;
  c.multiscale.levels = {1000, 4000};
  c.multiscale.landmark_weight = 50;
  c.landmark_weight = 0;
  EXPECT_EQ(LevelConfig(c, 0).landmark_weight, 50);
  EXPECT_EQ(LevelConfig(c, 1).landmark_weight, 50);
  EXPECT_EQ(LevelConfig(c, 2).landmark_weight, 0);  // the full meshes: energy.landmark_weight
  c.landmark_weight = 7;
  EXPECT_EQ(LevelConfig(c, 2).landmark_weight, 7);
}

TEST(MultiscalePipeline, CoarseToFineRunImprovesTheMapAndLogsEachLevel) {
  const std::string dir = testing::MakeTempDir("multiscale_run");
  const TriangleMesh spot =
      LoadMesh(std::string(LIBMATCH_SOURCE_DIR) + "/data/example/spot.obj").mesh;
  const SyntheticPair pair = MakeDeformedRemeshedPair(spot, ExampleDeformation, 0.1, 0.11);
  WriteMesh(dir + "/s.off", pair.source.V(), pair.source.F());
  WriteMesh(dir + "/t.off", pair.target.V(), pair.target.F());
  MatchConfig c;
  c.source = dir + "/s.off";
  c.target = dir + "/t.off";
  c.elastic.eta = 0.002;
  c.eta = Schedule::Constant(c.elastic.eta);
  c.beta = Schedule::Linear(1e3, 2e5, 20);
  c.threads = 2;
  c.solver.threads = 2;
  c.write_panel = false;
  c.multiscale.levels = {150};
  c.multiscale.iterations = {12, 4};
  c.multiscale.initial_level = 0;  // (the default would use the full meshes, below 10K vertices)
  c.output_directory = dir + "/out";
  RunOptions quiet;
  quiet.progress = nullptr;
  const RunSummary summary = RunMatch(c, quiet);
  ASSERT_TRUE(summary.finished);

  // log.csv: iterations numbered 1..N across levels, level 0 rows first, then level 1 rows.
  std::istringstream csv(ReadFile(dir + "/out/log.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::istringstream cells(line); std::getline(cells, line, ',');) header.push_back(line);
  const size_t level_column = std::find(header.begin(), header.end(), "level") - header.begin();
  ASSERT_LT(level_column, header.size()) << "log.csv has a level column";
  int rows = 0, last_level = 0;
  std::vector<int> per_level(2, 0);
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_EQ(std::stoi(line.substr(0, line.find(','))), rows);
    std::vector<std::string> cells;
    for (std::istringstream row(line); std::getline(row, line, ',');) cells.push_back(line);
    ASSERT_GT(cells.size(), level_column);
    const int level = std::stoi(cells[level_column]);
    ASSERT_TRUE(level == 0 || level == 1) << line;
    EXPECT_GE(level, last_level);
    last_level = level;
    ++per_level[level];
  }
  EXPECT_EQ(rows, summary.iterations);
  EXPECT_GE(per_level[0], 1);
  EXPECT_LE(per_level[0], 12);
  EXPECT_GE(per_level[1], 1);
  EXPECT_LE(per_level[1], 4);
  const std::string json = ReadFile(dir + "/out/summary.json");
  EXPECT_NE(json.find("\"levels\""), std::string::npos);
  EXPECT_NE(json.find("\"source_vertices\": 150"), std::string::npos) << json;
  // The initializer ran on the coarsest level (multiscale.initial_level 0) and was prolonged.
  EXPECT_NE(json.find("built on level 0 (150 × 150 vertices) and prolonged"), std::string::npos)
      << json;

  // The result lives on the full meshes and is closer to the ground truth than the initial map.
  const int nt = pair.target.num_vertices(), ft = pair.target.num_faces();
  const SurfaceMap initial =
      ReadSurfaceMap(dir + "/out/initial_map.txt", pair.source.num_vertices(), nt, ft);
  const SurfaceMap result =
      ReadSurfaceMap(dir + "/out/map.txt", pair.source.num_vertices(), nt, ft);
  const double before = testing::MeanMapDistance(initial, pair.ground_truth, pair.target);
  const double after = testing::MeanMapDistance(result, pair.ground_truth, pair.target);
  std::printf("multiscale: mean error %.4f -> %.4f (%d iterations)\n", before, after,
              summary.iterations);
  EXPECT_LT(after, 0.75 * before);  // measured 0.68 (0.71 with the edge-length simplification)
}

// Soft landmark anchors act on every level of a multiscale run: with a large weight the deformed
// source's landmark vertices end at their partners, far closer than without anchors.
TEST(MultiscalePipeline, LandmarkAnchorsPullTheLandmarksOnEveryLevel) {
  const std::string dir = testing::MakeTempDir("multiscale_anchors");
  const TriangleMesh spot =
      LoadMesh(std::string(LIBMATCH_SOURCE_DIR) + "/data/example/spot.obj").mesh;
  const SyntheticPair pair = MakeDeformedRemeshedPair(spot, ExampleDeformation, 0.12, 0.13);
  WriteMesh(dir + "/s.off", pair.source.V(), pair.source.F());
  WriteMesh(dir + "/t.off", pair.target.V(), pair.target.F());
  // Landmarks: three source vertices and a target vertex away from each one's true image (so
  // that the anchors, not the data, put them there).
  const int n = pair.source.num_vertices(), nt = pair.target.num_vertices();
  const std::vector<std::pair<int, int>> landmarks = {{0, nt / 2}, {n / 3, 5}, {2 * n / 3, nt - 1}};
  {
    std::ofstream out(dir + "/landmarks.txt");
    for (const auto& [a, b] : landmarks) out << a << " " << b << "\n";
  }
  MatchConfig c;
  c.source = dir + "/s.off";
  c.target = dir + "/t.off";
  c.initial_map.method = "nearest";
  c.initial_map.landmarks = dir + "/landmarks.txt";
  c.beta = Schedule::Linear(1e3, 2e5, 4);
  c.threads = 1;
  c.solver.threads = 1;
  c.write_panel = false;
  c.multiscale.levels = {120};
  c.multiscale.iterations = {4, 2};
  RunOptions quiet;
  quiet.progress = nullptr;
  auto landmark_gap = [&](double weight) {  // mean |y_s − x̃_t| over the landmarks
    c.multiscale.landmark_weight = weight;
    c.landmark_weight = weight;
    c.output_directory = dir + "/w" + std::to_string(static_cast<int>(weight));
    EXPECT_TRUE(RunMatch(c, quiet).finished);
    const Vertices Y = LoadMesh(c.output_directory + "/deformed_source.obj").mesh.V();
    double gap = 0;
    for (const auto& [a, b] : landmarks) gap += (Y.row(a) - pair.target.V().row(b)).norm();
    return gap / landmarks.size();
  };
  const double free = landmark_gap(0), anchored = landmark_gap(1e6);
  std::printf("landmark gap: %.4f without anchors, %.4f with\n", free, anchored);
  EXPECT_LT(anchored, 0.1 * free);
}

// A run stopped inside a level (the coarse one, then the full meshes) and resumed ends exactly as
// the uninterrupted run, with the same log.
TEST(MultiscalePipeline, ResumeContinuesInsideALevel) {
  const std::string dir = testing::MakeTempDir("multiscale_resume");
  const TriangleMesh spot =
      LoadMesh(std::string(LIBMATCH_SOURCE_DIR) + "/data/example/spot.obj").mesh;
  const SyntheticPair pair = MakeDeformedRemeshedPair(spot, ExampleDeformation, 0.12, 0.13);
  WriteMesh(dir + "/s.off", pair.source.V(), pair.source.F());
  WriteMesh(dir + "/t.off", pair.target.V(), pair.target.F());
  MatchConfig c;
  c.source = dir + "/s.off";
  c.target = dir + "/t.off";
  c.beta = Schedule::Linear(1e3, 2e5, 6);
  c.threads = 1;
  c.solver.threads = 1;
  c.write_panel = false;
  c.relative_tolerance = 0;  // every level runs all its iterations
  c.multiscale.levels = {120};
  c.multiscale.iterations = {6, 4};
  c.checkpoint_interval = 1;
  c.output_directory = dir + "/straight";
  RunOptions quiet;
  quiet.progress = nullptr;
  ASSERT_EQ(RunMatch(c, quiet).iterations, 10);
  const int n = pair.source.num_vertices(), nt = pair.target.num_vertices();
  const SurfaceMap straight =
      ReadSurfaceMap(dir + "/straight/map.txt", n, nt, pair.target.num_faces());
  const std::string straight_log = ReadFile(dir + "/straight/log.csv");
  // The default initial_level (-1) keeps meshes below 10K vertices at full resolution.
  EXPECT_EQ(ReadFile(dir + "/straight/summary.json").find("built on level"), std::string::npos);

  for (const int stop_after : {3, 8}) {  // inside level 0, inside level 1
    c.output_directory = dir + "/resumed" + std::to_string(stop_after);
    RunOptions killed = quiet;
    killed.stop_after = stop_after;
    const RunSummary partial = RunMatch(c, killed);
    ASSERT_FALSE(partial.finished);
    EXPECT_EQ(partial.iterations, stop_after);
    const std::string checkpoint = ReadFile(c.output_directory + "/checkpoint.txt");
    EXPECT_EQ(checkpoint.find("level 1\n") != std::string::npos, stop_after > 6) << stop_after;
    RunOptions resume = quiet;
    resume.resume = true;
    const RunSummary rest = RunMatch(c, resume);
    ASSERT_TRUE(rest.finished);
    EXPECT_EQ(rest.iterations, 10);
    const SurfaceMap b =
        ReadSurfaceMap(c.output_directory + "/map.txt", n, nt, pair.target.num_faces());
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(straight[i].face, b[i].face) << "stop after " << stop_after << ", row " << i;
      ASSERT_EQ(straight[i].bary, b[i].bary) << "stop after " << stop_after << ", row " << i;
    }
    // The same rows (energies, levels); only the timing columns may differ.
    std::istringstream x(straight_log), y(ReadFile(c.output_directory + "/log.csv"));
    int rows = 0;
    for (std::string a, b; std::getline(x, a) && std::getline(y, b); ++rows) {
      auto energies_and_level = [](std::string line) {
        std::vector<std::string> cells;
        for (std::istringstream row(line); std::getline(row, line, ',');) cells.push_back(line);
        cells.erase(cells.begin() + 15, cells.begin() + 19);  // seconds_p .. seconds_ytilde
        return cells;
      };
      EXPECT_EQ(energies_and_level(a), energies_and_level(b)) << "log row " << rows;
    }
    EXPECT_EQ(rows, 11);
  }
}

}  // namespace
}  // namespace libmatch
