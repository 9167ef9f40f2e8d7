// Test helpers for match-batch: small files and three tiny pairs (icosphere(2) against stretched
// copies of itself) with a manifest and a fast config.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "libmatch/driver/batch.h"
#include "libmatch/driver/batch_manifest.h"
#include "libmatch/mesh/generators.h"
#include "libmatch/mesh/mesh_io.h"
#include "test_support.h"

namespace libmatch::testing {

inline std::string Write(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

inline std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Three small pairs (icosphere(2) against stretched copies, vertex-to-vertex ground truth) and a
// config with 3 outer iterations and a checkpoint after each.
struct TinyBatch {
  std::string dir, data, output, manifest_path;
  BatchManifest manifest;
  BatchOptions options;

  explicit TinyBatch(const std::string& tag, const std::string& extra_pairs = "") {
    dir = MakeTempDir(tag);
    data = dir + "/data";
    output = dir + "/out";
    const TriangleMesh sphere = MakeIcosphere(2);
    std::filesystem::create_directories(data);
    WriteMesh(data + "/sphere.off", sphere.V(), sphere.F());
    for (const double s : {1.2, 1.4}) {
      Vertices V = sphere.V();
      V.col(0) *= s;
      V.col(2) /= s;
      WriteMesh(data + "/stretched" + std::to_string(static_cast<int>(10 * s)) + ".off", V,
                sphere.F());
    }
    std::string identity;
    for (int i = 0; i < sphere.num_vertices(); ++i) identity += std::to_string(i) + "\n";
    Write(data + "/identity.txt", identity);
    Write(dir + "/tiny.yaml",
          "model: injective\n"
          "initial_map: {method: nearest}\n"
          "schedule: {beta: {kind: linear, start: 1.0e+3, end: 1.0e+4, iterations: 3}}\n"
          "iterations: {max: 3}\n"
          "output: {checkpoint_interval: 1, panel: false}\n"
          "ground_truth: {type: v2v}\n");
    manifest_path = Write(dir + "/tiny_manifest.yaml",
                          "config: tiny.yaml\n"
                          "pairs:\n"
                          "  - {name: a, group: g, source: sphere.off, target: stretched12.off,"
                          " ground_truth: {source: identity.txt}}\n"
                          "  - {name: b, group: g, source: sphere.off, target: stretched14.off,"
                          " ground_truth: {source: identity.txt}}\n"
                          "  - {name: c, source: stretched12.off, target: sphere.off,"
                          " ground_truth: {source: identity.txt}, set: {model: bijective}}\n" +
                              extra_pairs);
    manifest = LoadBatchManifest(manifest_path);
    options.data_root = data;
    options.output_directory = output;
    options.match_program = std::string(LIBMATCH_BINARY_DIR) + "/bin/match";
    options.jobs = 2;
    options.log = nullptr;
  }
  MatchConfig Resolved(const std::string& name) const {
    for (const BatchPair& p : manifest.pairs)
      if (p.name == name) return ResolveBatchPair(manifest, p, data, output);
    throw std::logic_error("no pair " + name);
  }
  std::string Pair(const std::string& name) const { return output + "/" + name; }
  static const PairOutcome& Outcome(const BatchRunResult& r, const std::string& name) {
    for (const PairOutcome& o : r.outcomes)
      if (o.name == name) return o;
    throw std::logic_error("no outcome " + name);
  }
};

}  // namespace libmatch::testing
