// The in-memory variants of the driver's file inputs (used by the Python module): a config from
// YAML text and initial maps from landmark pairs held in memory, each equal to the file route.
#include <gtest/gtest.h>

#include <fstream>

#include "libmatch/driver/config.h"
#include "libmatch/driver/initial_maps.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

const char* kConfig =
    "source: meshes/a.off\n"
    "target: b.off\n"
    "energy: {alpha: 7, bending: discrete_shells}\n"
    "schedule:\n"
    "  beta: {kind: geometric, start: 10, end: 1000, iterations: 5}\n"
    "initial_map: {method: nearest, landmarks: pairs.txt}\n";

std::string WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

TEST(ConfigFromText, EqualsTheFileRoute) {
  const std::string dir = testing::MakeTempDir("config_text");
  const MatchConfig from_file =
      LoadMatchConfig(WriteFile(dir + "/run.yaml", kConfig), {"iterations.max=4"});
  const MatchConfig from_text =
      LoadMatchConfigFromText(kConfig, "run.yaml", dir, {"iterations.max=4"});
  EXPECT_EQ(from_text.source, dir + "/meshes/a.off");
  EXPECT_EQ(from_text.initial_map.landmarks, dir + "/pairs.txt");
  EXPECT_EQ(from_text.max_iterations, 4);
  EXPECT_EQ(from_text.config_path, "run.yaml");
  EXPECT_EQ(ConfigToYaml(from_text), ConfigToYaml(from_file));
}

TEST(ConfigFromText, ErrorsNameTheGivenNameAndLine) {
  auto error_of = [](const std::string& text) {
    try {
      LoadMatchConfigFromText(text, "config", "");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("source: a\ntarget: b\nenergy: {alpah: 1}\n"),
            "config:3: unknown key 'energy.alpah' (see `match --help` for the fields)");
  EXPECT_EQ(error_of("source: a\ntarget: b\nmodel: [\n").rfind("config:4: YAML syntax error: ", 0),
            0u);
  EXPECT_EQ(error_of("target: b\n"), "config: 'source' (the source mesh) is required");
}

TEST(InitialMapsFromLandmarks, EqualTheConfiguredFile) {
  const TriangleMesh source = MakeIcosphere(2);
  Vertices turned(source.num_vertices(), 3);  // the proper rotation (x, y, z) ↦ (y, x, −z)
  turned << source.V().col(1), source.V().col(0), -source.V().col(2);
  const TriangleMesh target = source.WithVertices(turned);
  LandmarkPairs landmarks;
  for (int v : {0, 11, 23, 40, 97}) landmarks.pairs.emplace_back(v, v);

  MatchConfig config;
  config.initial_map.method = "nearest";
  config.initial_map.align = "landmarks";
  config.threads = 1;
  const InitialMapPair from_memory = BuildInitialMaps(config, source, target, landmarks);
  std::string pairs;
  for (const auto& [s, t] : landmarks.pairs)
    pairs += std::to_string(s) + " " + std::to_string(t) + "\n";
  config.initial_map.landmarks =
      WriteFile(testing::MakeTempDir("landmark_pairs") + "/pairs.txt", pairs);
  const InitialMapPair from_file = BuildInitialMaps(config, source, target);

  EXPECT_EQ(from_memory.description, from_file.description);
  ASSERT_EQ(from_memory.P.size(), source.num_vertices());
  for (int i = 0; i < source.num_vertices(); ++i) {
    EXPECT_EQ(from_memory.P[i].face, from_file.P[i].face);
    EXPECT_EQ(from_memory.P[i].bary, from_file.P[i].bary);
  }
  // The alignment found the rotation: every vertex lands on its own copy.
  const Vertices mapped = from_memory.P.Apply(target.V(), target.F());
  EXPECT_LT((mapped - target.V()).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace libmatch
