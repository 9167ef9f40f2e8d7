// Batch runs over a dataset (`match-batch`): the pairs of a manifest (or of one shard of it), each
// run as a child `match` process in its own output directory, several at a time, resumable.
//
// Why child processes rather than threads in this process: a pair that aborts (a failed check in
// a library, an out-of-memory kill) takes only itself down; each run's memory is returned when it
// ends; its thread count is its own; it can be stopped alone; and each output directory is exactly
// what `match` writes when a user runs it by hand, log included. Starting a process costs
// milliseconds against minutes of matching.
//
// A pair's state is read from its directory <output>/<name>/ (RunMatch writes summary.json last
// and atomically, so its presence means a finished pair):
//   summary.json present                                   → finished, skipped
//   checkpoint.txt + config.yaml equal to the pair's config → resumed (`match --resume`)
//   anything else in the directory                          → wiped and run from the start
// Configs are compared with the thread count left out: a resumed run keeps the thread count it
// started with (the checkpoint is tied to the exact config), so changing --jobs never discards
// work.
#pragma once

#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "libmatch/driver/batch_manifest.h"
#include "libmatch/driver/config.h"

namespace libmatch {

struct BatchOptions {
  std::string data_root;         // data files of the manifest are relative to this
  std::string output_directory;  // pair p goes to output_directory/p.name
  std::string match_program;     // the `match` executable
  int jobs = 1;                  // pairs run at the same time
  // CPUs to share among the jobs (0: those this process may run on). With jobs > 1 each run gets
  // threads = max(1, cores / jobs) unless an override sets `threads` itself; with jobs = 1 the
  // config's value stands.
  int cores = 0;
  Shard shard;                         // which slice of the manifest
  std::vector<std::string> only;       // run only these pair names (after sharding; empty: all)
  int limit = -1;                      // at most this many pairs of the selection (-1: no limit)
  std::vector<std::string> overrides;  // --set key.path=value, applied after the manifest's
  std::FILE* log = stderr;             // one line per started/finished pair; null: quiet
  // Set (e.g. by a signal handler) to stop: running pairs get SIGTERM and keep their checkpoints.
  const volatile std::sig_atomic_t* stop = nullptr;
};

enum class PairAction {
  kSkip,     // finished earlier (summary.json present)
  kResume,   // interrupted with a usable checkpoint
  kRestart,  // leftovers without a usable checkpoint: wiped first
  kStart,    // nothing there yet
  kBusy,     // another match-batch holds this pair's lock
};
const char* PairActionName(PairAction action);

struct PairPlan {
  int position = 0;  // in the manifest
  MatchConfig config;
  PairAction action = PairAction::kStart;
  std::string reason;  // why (for the log)
};

// What would be done with a pair whose resolved config is `config` (reads its directory only).
PairPlan PlanPair(int position, const MatchConfig& config);

// The positions a run works on: the shard, then `only`, then `limit`. Throws InputError when a
// name in `only` is not in the manifest.
std::vector<int> SelectPairs(const BatchManifest& manifest, const BatchOptions& options);

struct PairOutcome {
  std::string name;
  PairAction action = PairAction::kStart;
  bool ran = false;  // a `match` process was started for it in this batch
  // When it ran: 0 finished, 2 bad input, 3 optimisation failed, 127 `match` not runnable,
  // -signal when the process was killed (e.g. on stop): then it stays resumable.
  int exit_code = 0;
  double seconds = 0;
};

struct BatchRunResult {
  std::vector<PairOutcome> outcomes;  // in manifest order of the selection
  int finished = 0;                   // ran to the end now
  int skipped = 0;                    // finished before
  int failed = 0;                     // exit code ≠ 0 (not counting stops)
  int busy = 0;                       // locked by another match-batch
  bool stopped = false;               // options.stop was set
};

// Resolves and checks every selected pair first (any InputError aborts before a run starts), then
// runs them `jobs` at a time. Each run's stdout and stderr go to <pair>/match.log; its resolved
// config to <pair>/batch_config.yaml; its exit code and time to <pair>/batch_status.json.
BatchRunResult RunBatch(const BatchManifest& manifest, const BatchOptions& options);

// The CPUs this process may run on (sched_getaffinity; hardware_concurrency as a fallback; ≥ 1).
int AvailableCores();

}  // namespace libmatch
