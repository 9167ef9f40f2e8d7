// A whole `match` run: load and normalise the meshes, build the initial maps, run the matcher
// with progress, logs and checkpoints, and write every output (atomically) in input units.
#pragma once

#include <csignal>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "libmatch/driver/config.h"
#include "libmatch/driver/matcher.h"

namespace libmatch {

struct RunOptions {
  bool resume = false;  // continue from <output>/checkpoint.txt (an InputError when absent)
  std::FILE* progress = stderr;  // progress lines (an updating line when a terminal); null: quiet
  // Stop after this many outer iterations of this invocation (simulates a killed run in tests;
  // -1 = no limit). The checkpoint is written before stopping.
  int stop_after = -1;
  // Set (e.g. by a SIGTERM handler) to stop after the current iteration; the checkpoint is written.
  const volatile std::sig_atomic_t* stop = nullptr;
  // Tests: called before each deformation step with the 1-based iteration; true rejects the step
  // as a solver failure would (through Matcher::SetStepObserver).
  std::function<bool(int iteration)> inject_step_failure;
};

struct RunSummary {
  std::string output_directory;
  int iterations = 0;
  std::string stop_reason;
  double seconds = 0;
  IterationRecord initial;  // energies of the initial state
  IterationRecord final;    // the last iteration
  bool finished = false;    // false when stopped by stop_after or `stop`
};

// The algorithm's part of an app configuration.
MatcherOptions ToMatcherOptions(const MatchConfig& config);

// Throws InputError for bad input (files, config) and SolveError when the optimisation fails.
RunSummary RunMatch(const MatchConfig& config, const RunOptions& options = {});

// Names of the files a run writes into its output directory.
struct OutputFiles {
  static constexpr const char* kMap = "map.txt";
  static constexpr const char* kMapReverse = "map_reverse.txt";
  static constexpr const char* kInitialMap = "initial_map.txt";
  static constexpr const char* kInitialMapReverse = "initial_map_reverse.txt";
  static constexpr const char* kDeformedSource = "deformed_source.obj";  // Y, target units
  static constexpr const char* kDeformedTarget = "deformed_target.obj";  // Ỹ, source units
  static constexpr const char* kRemeshedTarget = "remeshed_target.obj";  // P X̃ on the source mesh
  static constexpr const char* kConfig = "config.yaml";                  // resolved config
  static constexpr const char* kLogCsv = "log.csv";
  static constexpr const char* kLogJson = "log.json";
  static constexpr const char* kSummary = "summary.json";
  static constexpr const char* kCheckpoint = "checkpoint.txt";
  static constexpr const char* kPanel = "panel.png";  // target | initial | result
  static constexpr const char* kTexturedTarget = "target_textured.obj";  // + .mtl + _texture.png
  static constexpr const char* kTexturedSource = "source_textured.obj";  // UVs carried through P
  static constexpr const char* kNormalsSource = "source_normals.ply";    // target normals via P
  // evaluation/{initial,result}/summary.json + CSV curves, evaluation/comparison.csv

  // Every file name above, with the .mtl and texture images of the textured OBJs.
  static const std::vector<const char*>& All();
  static bool IsOutputName(const std::string& name);
};

}  // namespace libmatch
