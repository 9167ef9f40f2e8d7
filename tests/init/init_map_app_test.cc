// The init-map program end to end on generated meshes: files in, surface-map files out, exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>

#include "init_test_meshes.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

int RunInitMap(const std::string& args) {
  const std::string command =
      std::string(LIBMATCH_BINARY_DIR) + "/bin/init-map " + args + " > /dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class InitMapApp : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::ifstream(std::string(LIBMATCH_BINARY_DIR) + "/bin/init-map"))
      GTEST_SKIP() << "init-map not built";
    dir_ = testing::MakeTempDir("init_map_app");
    pair_ = testing::MakeEllipsoidPair(2, 3, 4);
    WriteMesh(dir_ + "/s.off", pair_.source.V(), pair_.source.F());
    WriteMesh(dir_ + "/t.off", pair_.target.V(), pair_.target.F());
    std::ofstream lm(dir_ + "/pairs.txt");
    lm << "# source target\n";
    for (const auto& [s, t] : pair_.landmarks.pairs) lm << s << " " << t << "\n";
  }
  std::string dir_;
  testing::MatchingPair pair_;
};

TEST_F(InitMapApp, EveryMethodWritesReadableMapsInBothDirections) {
  for (const std::string method :
       {"spectral --fmap-size 20 --zoomout 10:40",
        "spectral --fmap-size 20 --zoomout 10:40 --orientation-weight 1", "nearest", "orbifold",
        "hot", "hot --no-protrusion-cones",
        "hot --protrusion-prominence 0.3 --protrusion-mismatch 0.1", "hot --no-protrusion-guide",
        "hot --protrusion-guide-distance 0.1",
        "hot_zoomout --fmap-size 20 --zoomout 10:40 --pin-landmarks"}) {
    const std::string out = dir_ + "/P.map", rev = dir_ + "/Q.map";
    std::remove(out.c_str());
    std::remove(rev.c_str());
    ASSERT_EQ(RunInitMap("--source " + dir_ + "/s.off --target " + dir_ + "/t.off --landmarks " +
                         dir_ + "/pairs.txt --method " + method + " --output " + out +
                         " --reverse-output " + rev),
              kExitOk)
        << method;
    const SurfaceMap P = ReadSurfaceMap(out, pair_.source.num_vertices(),
                                        pair_.target.num_vertices(), pair_.target.num_faces());
    const SurfaceMap Q = ReadSurfaceMap(rev, pair_.target.num_vertices(),
                                        pair_.source.num_vertices(), pair_.source.num_faces());
    EXPECT_EQ(P.size(), pair_.source.num_vertices());
    EXPECT_EQ(Q.size(), pair_.target.num_vertices());
  }
}

TEST_F(InitMapApp, BadInputExitsWithCode2) {
  const std::string base =
      "--source " + dir_ + "/s.off --target " + dir_ + "/t.off --output " + dir_ + "/x.map";
  EXPECT_EQ(RunInitMap(base + " --method spectral"), kExitBadInput);  // no landmarks
  EXPECT_EQ(RunInitMap(base + " --method bogus --landmarks " + dir_ + "/pairs.txt"), kExitBadInput);
  EXPECT_EQ(RunInitMap(base + " --method hot --protrusion-prominence -1 --landmarks " + dir_ +
                       "/pairs.txt"),
            kExitBadInput);
  for (const char* w : {"-1", "nan", "inf", "x"})
    EXPECT_EQ(RunInitMap(base + " --method spectral --orientation-weight " + w + " --landmarks " +
                         dir_ + "/pairs.txt"),
              kExitBadInput)
        << w;
  for (const char* method : {"nearest", "hot", "hot_zoomout", "orbifold"})
    EXPECT_EQ(RunInitMap(base + " --method " + method + " --orientation-weight 1 --landmarks " +
                         dir_ + "/pairs.txt"),
              kExitBadInput)
        << method << " has no functional-map fit to weight";
  EXPECT_FALSE(std::ifstream(dir_ + "/x.map")) << "no partial output";
  EXPECT_EQ(RunInitMap("--source " + dir_ + "/missing.off --target " + dir_ +
                       "/t.off --method nearest --output " + dir_ + "/x.map"),
            kExitBadInput);
  const TriangleMesh torus = MakeTorus(12, 8);
  WriteMesh(dir_ + "/torus.off", torus.V(), torus.F());
  std::ofstream(dir_ + "/torus_pairs.txt") << "0 0\n20 20\n50 50\n";
  EXPECT_EQ(RunInitMap("--source " + dir_ + "/torus.off --target " + dir_ +
                       "/torus.off --method orbifold "
                       "--landmarks " +
                       dir_ + "/torus_pairs.txt --output " + dir_ + "/x.map"),
            kExitBadInput);
}

// init-map's exit code and what it printed on stderr.
std::pair<int, std::string> RunInitMapCapture(const std::string& args, const std::string& log) {
  const std::string command =
      std::string(LIBMATCH_BINARY_DIR) + "/bin/init-map " + args + " > /dev/null 2> " + log;
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())};
}

TEST_F(InitMapApp, HotRefusesBadInputNamingTheFileOrLandmark) {
  const std::string log = dir_ + "/err.txt", out = dir_ + "/hot.map";
  const TriangleMesh torus = MakeTorus(12, 8);
  WriteMesh(dir_ + "/torus.off", torus.V(), torus.F());
  std::ofstream(dir_ + "/torus_pairs.txt") << "0 0\n20 20\n50 50\n";
  auto [code, err] = RunInitMapCapture("--source " + dir_ + "/s.off --target " + dir_ +
                                           "/torus.off --method hot --landmarks " + dir_ +
                                           "/torus_pairs.txt --output " + out,
                                       log);
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_NE(err.find(dir_ + "/torus.off"), std::string::npos) << err;
  EXPECT_NE(err.find("genus 1"), std::string::npos) << err;
  std::ofstream(dir_ + "/two.txt")
      << pair_.landmarks.pairs[0].first << " " << pair_.landmarks.pairs[0].second << "\n"
      << pair_.landmarks.pairs[1].first << " " << pair_.landmarks.pairs[1].second << "\n";
  std::tie(code, err) =
      RunInitMapCapture("--source " + dir_ + "/s.off --target " + dir_ +
                            "/t.off --method hot --landmarks " + dir_ + "/two.txt --output " + out,
                        log);
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_NE(err.find("at least 3"), std::string::npos) << err;
  std::tie(code, err) = RunInitMapCapture("--source " + dir_ + "/s.off --target " + dir_ +
                                              "/t.off --method hot_zoomout --landmarks " + dir_ +
                                              "/two.txt --output " + out,
                                          log);
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_NE(err.find("'hot_zoomout' needs at least 3"), std::string::npos) << err;
  std::tie(code, err) =
      RunInitMapCapture("--source " + dir_ + "/s.off --target " + dir_ +
                            "/t.off --method hot_zoomout --no-zoomout --landmarks " + dir_ +
                            "/pairs.txt --output " + out,
                        log);
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_NE(err.find("ZoomOut is off"), std::string::npos) << err;
  EXPECT_FALSE(std::ifstream(out)) << "no output after an error";
  // Landmark guidance steers ZoomOut, which hot does not run: refused, not ignored.
  for (const std::string flag :
       {"--landmark-guidance select", "--select-guidance", "--landmark-guidance strong"}) {
    std::tie(code, err) =
        RunInitMapCapture("--source " + dir_ + "/s.off --target " + dir_ + "/t.off --method hot " +
                              flag + " --landmarks " + dir_ + "/pairs.txt --output " + out,
                          log);
    EXPECT_EQ(code, kExitBadInput) << flag;
    EXPECT_NE(err.find("method 'hot' does not run"), std::string::npos) << err;
    EXPECT_NE(err.find("hot_zoomout"), std::string::npos) << err;
    EXPECT_FALSE(std::ifstream(out)) << "no output after an error";
  }
  std::tie(code, err) = RunInitMapCapture("--source " + dir_ + "/s.off --target " + dir_ +
                                              "/t.off --method hot_zoomout --select-guidance "
                                              "--landmarks " +
                                              dir_ + "/pairs.txt --output " + out,
                                          log);
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_NE(err.find("hot_zoomout takes none, moderate or strong"), std::string::npos) << err;
  // Landmark pair 2 moved onto a neighbour of landmark pair 0 on the target.
  const int a = pair_.landmarks.pairs[0].second;
  int neighbour = -1;
  for (int e = 0; e < pair_.target.num_edges(); ++e)
    for (int k = 0; k < 2; ++k)
      if (pair_.target.edges()(e, k) == a) neighbour = pair_.target.edges()(e, 1 - k);
  ASSERT_GE(neighbour, 0);
  std::ofstream adjacent(dir_ + "/adjacent.txt");
  for (int k = 0; k < pair_.landmarks.size(); ++k)
    adjacent << pair_.landmarks.pairs[k].first << " "
             << (k == 2 ? neighbour : pair_.landmarks.pairs[k].second) << "\n";
  adjacent.close();
  std::tie(code, err) = RunInitMapCapture("--source " + dir_ + "/s.off --target " + dir_ +
                                              "/t.off --method hot --landmarks " + dir_ +
                                              "/adjacent.txt --output " + out,
                                          log);
  EXPECT_EQ(code, kExitBadInput);
  EXPECT_NE(err.find(dir_ + "/t.off"), std::string::npos) << err;
  EXPECT_NE(err.find("cones 0 and 2"), std::string::npos) << err;
  EXPECT_NE(err.find("adjacent"), std::string::npos) << err;
  EXPECT_FALSE(std::ifstream(out).good());  // nothing written
}

}  // namespace
}  // namespace libmatch
