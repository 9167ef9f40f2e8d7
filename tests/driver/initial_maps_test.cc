// The driver's built-in initial maps: spectral with landmark guidance
// (initial_map.spectral.landmark_guidance), hot.
#include "libmatch/driver/initial_maps.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/synthetic/deformed_pair.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

struct GuidedCase {
  TriangleMesh source, target;
  std::vector<std::pair<int, int>> landmarks;
  MatchConfig config;
};

// A coarse spot and its deformed, remeshed copy at unit area; 6 landmarks from the ground truth.
const GuidedCase& Case() {
  static const GuidedCase c = [] {
    const TriangleMesh spot =
        LoadMesh(std::string(LIBMATCH_SOURCE_DIR) + "/data/example/spot.obj").mesh;
    const SyntheticPair p = MakeDeformedRemeshedPair(spot, ExampleDeformation, 0.12, 0.13);
    const Similarity s = UnitAreaSimilarity(p.source), t = UnitAreaSimilarity(p.target);
    GuidedCase out{p.source.WithVertices(s.Apply(p.source.V())),
                   p.target.WithVertices(t.Apply(p.target.V())),
                   {},
                   {}};
    const Eigen::VectorXi to = p.ground_truth.ToVertexMap(p.target);
    const std::string path = testing::MakeTempDir("guided_init") + "/landmarks.txt";
    std::ofstream file(path);
    for (int k = 0; k < 6; ++k) {
      const int v = k * (out.source.num_vertices() / 6);
      out.landmarks.emplace_back(v, to[v]);
      file << v << " " << to[v] << "\n";
    }
    out.config.initial_map.method = "spectral";
    out.config.initial_map.landmarks = path;
    return out;
  }();
  return c;
}

InitialMapPair Build(const std::string& guidance) {
  MatchConfig config = Case().config;
  config.initial_map.landmark_guidance = guidance;
  return BuildInitialMaps(config, Case().source, Case().target);
}

bool SameMap(const SurfaceMap& a, const SurfaceMap& b) {
  if (a.size() != b.size()) return false;
  for (int i = 0; i < a.size(); ++i)
    if (a[i].face != b[i].face || a[i].bary != b[i].bary) return false;
  return true;
}

TEST(DriverInitialMaps, StrongGuidancePinsTheLandmarks) {
  const InitialMapPair strong = Build("strong");
  EXPECT_NE(strong.description.find("landmark guidance strong"), std::string::npos)
      << strong.description;
  const Vertices at = strong.P.Apply(Case().target.V(), Case().target.F());
  for (const auto& [s, t] : Case().landmarks)
    EXPECT_LT((at.row(s) - Case().target.V().row(t)).norm(), 1e-9) << "landmark " << s;
  EXPECT_FALSE(SameMap(strong.P, Build("none").P));
}

TEST(DriverInitialMaps, SelectReturnsOneCandidateExactly) {
  const InitialMapPair selected = Build("select");
  const size_t at = selected.description.find("selected: ");
  ASSERT_NE(at, std::string::npos) << selected.description;
  const std::string name =
      selected.description.substr(at + 10, selected.description.find(' ', at + 10) - at - 10);
  ASSERT_TRUE(name == "none" || name == "moderate" || name == "strong") << name;
  const InitialMapPair named = Build(name);
  EXPECT_TRUE(SameMap(selected.P, named.P));
  EXPECT_TRUE(SameMap(selected.Q, named.Q));
}

TEST(DriverInitialMaps, GuidanceForAMethodWithoutZoomOutIsAnError) {
  MatchConfig config = Case().config;
  config.initial_map.method = "hot";
  config.initial_map.landmark_guidance = "select";
  try {
    BuildInitialMaps(config, Case().source, Case().target);
    ADD_FAILURE() << "hot with landmark guidance select was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("initial_map.spectral.landmark_guidance select"), std::string::npos)
        << what;
    EXPECT_NE(what.find("'hot'"), std::string::npos) << what;
  }
}

TEST(DriverInitialMaps, HotUsesEveryLandmarkAsAnExactCone) {
  MatchConfig config = Case().config;
  config.initial_map.method = "hot";
  const InitialMapPair hot = BuildInitialMaps(config, Case().source, Case().target);
  EXPECT_NE(hot.description.find("hot initial maps from 6 landmarks"), std::string::npos)
      << hot.description;
  const Vertices at = hot.P.Apply(Case().target.V(), Case().target.F());
  const Vertices back = hot.Q.Apply(Case().source.V(), Case().source.F());
  for (const auto& [s, t] : Case().landmarks) {
    EXPECT_LT((at.row(s) - Case().target.V().row(t)).norm(), 1e-12) << "landmark " << s;
    EXPECT_LT((back.row(t) - Case().source.V().row(s)).norm(), 1e-12) << "landmark " << s;
  }
}

}  // namespace
}  // namespace libmatch
