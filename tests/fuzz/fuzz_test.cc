// Deterministic mutation fuzzing of every file parser, in-process: meshes (OFF, OBJ, PLY ASCII and
// binary), surface and vertex maps, .vts and landmark-pair files, YAML configs, batch manifests and
// checkpoints. Each case mutates a valid seed file (seeded, reproducible), parses it, and demands
// that the parser either accepts it with its documented guarantees holding or throws InputError;
// anything else (another exception, a crash, a sanitizer report, a case taking seconds) fails.
//
// LIBMATCH_FUZZ_CASES (default 2000; 1000 in the sanitized CI run) sets the cases per format and
// LIBMATCH_FUZZ_SEED (default 1) the seed: scripts/fuzz.sh runs many more. A failing case is saved
// under the temporary folder and named in the failure message.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "libmatch/driver/batch_manifest.h"
#include "libmatch/driver/checkpoint.h"
#include "libmatch/driver/config.h"
#include "libmatch/init/landmark_files.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/util/error.h"
#include "test_support.h"

namespace libmatch {
namespace {

namespace fs = std::filesystem;

long EnvOr(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// Mutations that reach parsers' corners: bytes flipped, inserted, deleted; lines duplicated,
// dropped, swapped; numbers replaced by hostile values; truncation; splices of other seeds.
class Mutator {
 public:
  explicit Mutator(uint64_t seed) : rng_(seed) {}

  std::string Mutate(std::string s, const std::vector<std::string>& seeds) {
    const int n = 1 + Pick(4);
    for (int k = 0; k < n; ++k) s = MutateOnce(std::move(s), seeds);
    return s;
  }

 private:
  size_t Pick(size_t n) {
    return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(rng_);
  }

  std::string MutateOnce(std::string s, const std::vector<std::string>& seeds) {
    static const char* kValues[] = {"-1",
                                    "0",
                                    "1",
                                    "-0",
                                    "2147483647",
                                    "2147483648",
                                    "-2147483649",
                                    "99999999999",
                                    "9223372036854775808",
                                    "1e999",
                                    "-1e999",
                                    "1e-320",
                                    "nan",
                                    "inf",
                                    "-inf",
                                    "0x10",
                                    "1.5",
                                    "",
                                    " ",
                                    "\t",
                                    "\r",
                                    "#",
                                    "~",
                                    "null",
                                    "[]",
                                    "{}",
                                    "'",
                                    "\"",
                                    ":",
                                    "- ",
                                    "\xEF\xBB\xBF",
                                    "\xff\xfe"};
    static const char kBytes[] = " \n\t\r0123456789.-+eE#:/[]{},'\"abcxyz\xff";
    switch (Pick(10)) {
      case 0:  // flip a byte
        if (!s.empty()) s[Pick(s.size())] ^= static_cast<char>(1 << Pick(8));
        return s;
      case 1:  // insert a byte
        s.insert(s.begin() + static_cast<long>(Pick(s.size() + 1)),
                 kBytes[Pick(sizeof kBytes - 1)]);
        return s;
      case 2: {  // delete a range
        if (s.empty()) return s;
        const size_t at = Pick(s.size());
        return s.erase(at, 1 + Pick(std::min<size_t>(16, s.size() - at)));
      }
      case 3: {  // truncate
        return s.substr(0, Pick(s.size() + 1));
      }
      case 4:
      case 5: {  // replace a number (or any token) by a hostile value
        std::vector<size_t> starts;
        for (size_t i = 0; i < s.size(); ++i)
          if ((std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '-') &&
              (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]))))
            starts.push_back(i);
        if (starts.empty()) return s;
        const size_t a = starts[Pick(starts.size())];
        size_t b = a + 1;
        while (b < s.size() && (std::isalnum(static_cast<unsigned char>(s[b])) || s[b] == '.' ||
                                s[b] == '-' || s[b] == '+'))
          ++b;
        return s.replace(a, b - a, kValues[Pick(sizeof kValues / sizeof *kValues)]);
      }
      default: {  // line operations
        std::vector<std::string> lines;
        std::stringstream ss(s);
        for (std::string l; std::getline(ss, l);) lines.push_back(l);
        if (lines.empty()) return s;
        const size_t i = Pick(lines.size()), j = Pick(lines.size());
        switch (Pick(5)) {
          case 0:
            lines.insert(lines.begin() + static_cast<long>(i), lines[j]);
            break;
          case 1:
            lines.erase(lines.begin() + static_cast<long>(i));
            break;
          case 2:
            std::swap(lines[i], lines[j]);
            break;
          case 3: {  // a line of another seed
            std::stringstream other(seeds[Pick(seeds.size())]);
            std::vector<std::string> o;
            for (std::string l; std::getline(other, l);) o.push_back(l);
            if (!o.empty()) lines.insert(lines.begin() + static_cast<long>(i), o[Pick(o.size())]);
            break;
          }
          default:
            lines[i] += std::string(" ") + kValues[Pick(sizeof kValues / sizeof *kValues)];
        }
        std::string out;
        for (const std::string& l : lines) out += l + "\n";
        return out;
      }
    }
  }

  std::mt19937_64 rng_;
};

struct FuzzStats {
  long cases = 0, accepted = 0, refused = 0;
};

// Runs the cases of one format: `parse(path)` must return (accepted, its guarantees checked
// inside with EXPECT/ASSERT) or throw InputError.
FuzzStats Fuzz(const std::string& format, const std::string& dir, const std::string& extension,
               const std::vector<std::string>& seeds,
               const std::function<void(const std::string&)>& parse) {
  const long cases = EnvOr("LIBMATCH_FUZZ_CASES", 2000);
  const uint64_t base_seed = static_cast<uint64_t>(EnvOr("LIBMATCH_FUZZ_SEED", 1));
  FuzzStats stats;
  const std::string path = dir + "/case" + extension;
  for (long k = 0; k < cases; ++k) {
    Mutator mutator(base_seed * 1000003u + std::hash<std::string>()(format) +
                    static_cast<uint64_t>(k));
    const std::string bytes = mutator.Mutate(seeds[static_cast<size_t>(k) % seeds.size()], seeds);
    WriteFile(path, bytes);
    const auto start = std::chrono::steady_clock::now();
    std::string failure;
    try {
      parse(path);
      ++stats.accepted;
    } catch (const InputError&) {
      ++stats.refused;
    } catch (const std::exception& e) {
      failure = std::string("threw a non-InputError exception: ") + e.what();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (failure.empty() && seconds > 2.0)
      failure = "took " + std::to_string(seconds) + " s (a hang?)";
    if (failure.empty() && ::testing::Test::HasFailure()) failure = "broke a guarantee (see above)";
    if (!failure.empty()) {
      const std::string saved = dir + "/failing-" + std::to_string(k) + extension;
      WriteFile(saved, bytes);
      ADD_FAILURE() << format << " case " << k << " (LIBMATCH_FUZZ_SEED=" << base_seed << ") "
                    << failure << "; input saved as " << saved;
      break;
    }
    ++stats.cases;
  }
  std::printf("fuzz %s: %ld cases, %ld accepted, %ld refused with InputError\n", format.c_str(),
              stats.cases, stats.accepted, stats.refused);
  return stats;
}

// A small closed mesh and an open one: the seeds of every format.
const TriangleMesh& Sphere() {
  static const TriangleMesh mesh = MakeIcosphere(1);
  return mesh;
}
const TriangleMesh& Grid() {
  static const TriangleMesh mesh = MakeGrid(3, 2);
  return mesh;
}

std::vector<std::string> MeshSeeds(const std::string& dir, const std::string& ext,
                                   bool binary_ply = false) {
  std::vector<std::string> seeds;
  for (const TriangleMesh* m : {&Sphere(), &Grid()}) {
    const std::string p = dir + "/seed" + ext;
    WriteMesh(p, m->V(), m->F(), binary_ply);
    seeds.push_back(ReadFile(p));
  }
  return seeds;
}

void ExpectValidMesh(const std::string& path) {
  const LoadedMesh loaded = LoadMesh(path);
  const MeshReport report = ValidateMesh(loaded.mesh.V(), loaded.mesh.F());
  ASSERT_TRUE(report.ok()) << "LoadMesh accepted an invalid mesh: " << report.Summary();
}

TEST(Fuzz, MeshReaders) {
  const std::string dir = testing::MakeTempDir("fuzz_mesh");
  long total = 0;
  for (const auto& [ext, binary] : std::vector<std::pair<std::string, bool>>{
           {".off", false}, {".obj", false}, {".ply", false}, {".ply", true}}) {
    const std::vector<std::string> seeds = MeshSeeds(dir, ext, binary);
    total += Fuzz(std::string(binary ? "binary" : "ascii") + ext, dir, ext, seeds, ExpectValidMesh)
                 .cases;
  }
  EXPECT_GT(total, 0);
}

TEST(Fuzz, MapAndLandmarkReaders) {
  const std::string dir = testing::MakeTempDir("fuzz_maps");
  const TriangleMesh& a = Sphere();
  const int n = a.num_vertices(), f = a.num_faces();
  // A surface map of the sphere onto itself, a vertex map, .vts files of both flavours, pairs.
  std::vector<SurfacePoint> points;
  for (int v = 0; v < n; ++v) points.push_back({v % f, Eigen::Vector3d(0.2, 0.3, 0.5)});
  WriteSurfaceMap(dir + "/seed.txt", SurfaceMap(points), n, f);
  const std::vector<std::string> map_seeds = {ReadFile(dir + "/seed.txt")};
  Fuzz("surface map", dir, ".map", map_seeds, [&](const std::string& path) {
    const SurfaceMap m = ReadSurfaceMap(path, n, n, f);
    ASSERT_EQ(m.size(), n);
    EXPECT_NO_THROW(m.Check(f, 1e-6));
  });
  std::string v2v, vts1, vts4, pairs;
  for (int v = 0; v < n; ++v) v2v += std::to_string((v * 7) % n) + "\n";
  for (int v = 0; v < 6; ++v) {
    vts1 += std::to_string(v + 1) + "\n";
    vts4 += std::to_string(v) + " 0.5 0.25 1\n";
    pairs += std::to_string(v) + " " + std::to_string(n - 1 - v) + "\n";
  }
  Fuzz("vertex map", dir, ".v2v", {v2v}, [&](const std::string& path) {
    const Eigen::VectorXi m = ReadVertexMap(path, n, n);
    ASSERT_EQ(m.size(), n);
    EXPECT_TRUE(m.minCoeff() >= 0 && m.maxCoeff() < n);
  });
  WriteFile(dir + "/target.vts", vts4);
  Fuzz("vts", dir, ".vts", {vts1, vts4, "# landmarks\n" + vts1}, [&](const std::string& path) {
    LandmarkFiles files;
    files.source_vts = path;
    files.target_vts = path;
    files.lines = {0, 2};
    const LandmarkPairs lm = ReadLandmarkFiles(files, n, n);
    for (const auto& [s, t] : lm.pairs) EXPECT_TRUE(s >= 0 && s < n && t >= 0 && t < n);
  });
  Fuzz("landmark pairs", dir, ".pairs", {pairs}, [&](const std::string& path) {
    LandmarkFiles files;
    files.pairs = path;
    const LandmarkPairs lm = ReadLandmarkFiles(files, n, n);
    for (const auto& [s, t] : lm.pairs) EXPECT_TRUE(s >= 0 && s < n && t >= 0 && t < n);
  });
}

TEST(Fuzz, ConfigReader) {
  const std::string dir = testing::MakeTempDir("fuzz_config");
  WriteMesh(dir + "/a.off", Sphere().V(), Sphere().F());
  MatchConfig c;
  c.source = dir + "/a.off";
  c.target = dir + "/a.off";
  c.initial_map.landmark_lines = {0, 1};
  c.eta_scheduled = true;
  c.eta = Schedule::Linear(0.1, 0.01, 20);
  const std::vector<std::string> seeds = {
      ConfigToYaml(c),
      "source: a.off\ntarget: a.off\nmodel: injective\nschedule:\n  beta: {kind: geometric, start: "
      "1, end: 100, "
      "iterations: 5}\niterations: {max: 3, patience: 2}\n",
      "source: a.off\ntarget: a.off\ninitial_map:\n  method: spectral\n  spectral: {fmap_size: 10, "
      "zoomout_start: 5, "
      "zoomout_end: 20}\noutput: {checkpoint_interval: 0, directory: out}\n"};
  Fuzz("config", dir, ".yaml", seeds, [&](const std::string& path) {
    const MatchConfig loaded = LoadMatchConfig(path, {"threads=1"});
    // What is accepted round-trips: the saved form loads to the same saved form.
    const std::string saved = ConfigToYaml(loaded);
    WriteFile(dir + "/saved.yaml", saved);
    EXPECT_EQ(ConfigToYaml(LoadMatchConfig(dir + "/saved.yaml")), saved);
    EXPECT_GE(loaded.max_iterations, 0);
    EXPECT_GE(loaded.checkpoint_interval, 0);
  });
}

TEST(Fuzz, BatchManifestReader) {
  const std::string dir = testing::MakeTempDir("fuzz_manifest");
  WriteFile(dir + "/base.yaml", "source: x.off\ntarget: x.off\n");
  const std::vector<std::string> seeds = {
      "description: two pairs\nconfig: base.yaml\nset: {iterations.max: 3}\npairs:\n"
      "  - {name: a-b, group: g, source: a.off, target: b.off}\n"
      "  - name: c\n    source: c.off\n    target: d.off\n    initial_map: {landmarks: l.txt}\n"
      "    ground_truth: {source: s.vts, target: t.vts}\n    set: [\"energy.eta=0.1\"]\n"};
  Fuzz("manifest", dir, ".manifest", seeds, [&](const std::string& path) {
    const BatchManifest m = LoadBatchManifest(path);
    ASSERT_FALSE(m.pairs.empty());
    for (const BatchPair& p : m.pairs) {
      const MatchConfig c = ResolveBatchPair(m, p, dir, dir + "/out");
      EXPECT_FALSE(c.source.empty());
    }
  });
}

TEST(Fuzz, CheckpointReader) {
  const std::string dir = testing::MakeTempDir("fuzz_checkpoint");
  const TriangleMesh& a = Sphere();
  const TriangleMesh& b = Grid();
  MatchState s;
  s.iteration = 7;
  s.last_energy = 1.25;
  s.radius_forward = 10;
  s.Y = a.V();
  s.Ytilde = b.V();
  std::vector<SurfacePoint> p, q;
  for (int v = 0; v < a.num_vertices(); ++v)
    p.push_back({v % b.num_faces(), Eigen::Vector3d(1, 0, 0)});
  for (int v = 0; v < b.num_vertices(); ++v)
    q.push_back({v % a.num_faces(), Eigen::Vector3d(0.5, 0.5, 0)});
  s.P = SurfaceMap(p);
  s.Q = SurfaceMap(q);
  const uint64_t fingerprint = 12345;
  SaveCheckpoint(dir + "/seed.txt", s, fingerprint);
  Fuzz("checkpoint", dir, ".checkpoint", {ReadFile(dir + "/seed.txt")},
       [&](const std::string& path) {
         const MatchState r = LoadCheckpoint(path, fingerprint, a.num_vertices(), a.num_faces(),
                                             b.num_vertices(), b.num_faces());
         EXPECT_TRUE(r.Y.allFinite() && r.Ytilde.allFinite());
         EXPECT_NO_THROW(r.P.Check(b.num_faces(), 1e-6));
         EXPECT_NO_THROW(r.Q.Check(a.num_faces(), 1e-6));
         EXPECT_GE(r.iteration, 0);
       });
}

}  // namespace
}  // namespace libmatch
