// A batch manifest: the list of mesh pairs of a dataset run (`match-batch`), each with its config
// and data files, plus the deterministic sharding that splits the list over machines.
//
// Manifest (YAML; unknown keys are errors naming the key, the file and the line):
//   description: free text                       (optional)
//   config: ../faust_inter.yaml                  default config of every pair, relative to the
//   manifest set: {iterations.max: 300}                   default overrides (a mapping, or a list
//   of "key=value") pairs:
//     - name: 000-010                            output sub-directory (default: <source
//     stem>-<target stem>)
//       group: inter                             class label for per-class sums (optional)
//       config: ...                              this pair's config (optional)
//       source: faust_r/off/tr_reg_000.off       data files: relative to the data root
//       target: faust_r/off/tr_reg_010.off
//       initial_map: {source_landmarks: ..., target_landmarks: ...}   (also file, reverse_file,
//       landmarks) ground_truth: {source: ..., target: ..., target_symmetric: ...} set:
//       {energy.eta: 0.01}                  this pair's overrides
//
// The manifest names the data, the config the parameters: every data-file field of the config
// (source, target, initial_map.{file, reverse_file, landmarks, source_landmarks, target_landmarks},
// ground_truth.{source, target, target_symmetric}) is replaced by the pair's value, or cleared when
// the pair does not name it, so a config's example paths can never leak into another pair.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "libmatch/driver/config.h"

namespace libmatch {

struct BatchPair {
  std::string name;    // unique; letters, digits, '.', '_', '+', '-' (not starting with '.')
  std::string group;   // "" when the manifest gives none
  std::string config;  // config file, absolute
  // (config field, path as written in the manifest) for every data file the pair names.
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> overrides;  // "key.path=value": the manifest's defaults, then the pair's
  int line = 0;                        // 1-based line of the pair in the manifest
};

struct BatchManifest {
  std::string path;
  std::string description;
  std::vector<BatchPair> pairs;  // in manifest order
};

// The config fields a pair may name as data files, in the order they are applied.
const std::vector<std::string>& BatchDataFields();

// Reads and checks a manifest; throws InputError naming the file and line of any problem.
BatchManifest LoadBatchManifest(const std::string& path);

// A slice of a manifest: the pairs at 0-based positions k with k mod count == index.
struct Shard {
  int index = 0;  // 0-based: 0 ≤ index < count
  int count = 1;
};

// Parses "i/N" (0-based i); throws InputError for anything else or i ∉ [0, N).
Shard ParseShard(const std::string& text);

// Positions (0-based, increasing) of the pairs of `shard` among `num_pairs`.
std::vector<int> ShardPositions(int num_pairs, const Shard& shard);

// The config a pair runs with: LoadMatchConfig(pair.config, overrides) where the overrides are the
// pair's (defaults first), then its data files (resolved against `data_root` unless absolute;
// absent ones cleared), then `extra_overrides` (the command line's --set, applied last). The
// output directory is `output_root`/name. Every path is absolute. Throws InputError prefixed with
// the manifest file, line and pair name.
MatchConfig ResolveBatchPair(const BatchManifest& manifest, const BatchPair& pair,
                             const std::string& data_root, const std::string& output_root,
                             const std::vector<std::string>& extra_overrides = {});

// Throws InputError (manifest, line, pair, field, path) when a data file the config names is
// missing.
void CheckPairFiles(const BatchManifest& manifest, const BatchPair& pair,
                    const MatchConfig& config);

}  // namespace libmatch
