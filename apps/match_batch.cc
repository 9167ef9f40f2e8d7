// match-batch --manifest FILE --data-root DIR [--output DIR] [--jobs N] [--shard i/N] [--only
// NAMES]
//             [--limit N] [--collect-only] [--config FILE] [--set key.path=value ...] [--match
//             PATH] [--quiet]
// Runs the pairs of a dataset manifest with `match`, resumably and in parallel, and collects
// every pair's summary into collected.csv / collected.md.
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "libmatch/driver/batch.h"
#include "libmatch/driver/batch_manifest.h"
#include "libmatch/driver/batch_results.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parse.h"
#include "libmatch/util/stop_signal.h"

namespace {

void PrintUsage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: match-batch --manifest FILE --data-root DIR [--output DIR] [--jobs N] [--shard i/N]\n"
      "                   [--only NAME,...] [--limit N] [--collect-only] [--config FILE]\n"
      "                   [--set key.path=value ...] [--match PATH] [--quiet]\n"
      "\n"
      "Runs every pair of a dataset manifest (configs/manifests/*.yaml) with `match`, each in\n"
      "OUTPUT/<pair name>/, and collects their summaries into OUTPUT/collected.csv and "
      "collected.md.\n"
      "\n"
      "  --manifest FILE   the pairs (YAML; see docs/batch.md); config paths are relative to it\n"
      "  --data-root DIR   the manifest's mesh, landmark and ground-truth paths are relative to "
      "this\n"
      "  --output DIR      batch output (default out/batch/<manifest name>)\n"
      "  --jobs N          pairs run at the same time (default 1); with N > 1 each run gets\n"
      "                    threads = max(1, cores / N) unless --set threads=... is given\n"
      "  --shard i/N       run only the pairs at manifest positions k with k mod N = i (i "
      "0-based,\n"
      "                    0 <= i < N): N machines or array tasks split a manifest without "
      "overlap\n"
      "  --only NAMES      run only these pairs (comma-separated names; after --shard)\n"
      "  --limit N         run at most the first N pairs of the selection\n"
      "  --collect-only    run nothing: rebuild the collected tables from what is there\n"
      "  --config FILE     every pair's config instead of the manifest's (e.g. "
      "configs/fast/shrec.yaml)\n"
      "  --set K=V         override a config field for every pair (after the manifest's own)\n"
      "  --match PATH      the match program (default: `match` beside this program)\n"
      "  --quiet           no per-pair lines\n"
      "\n"
      "Resumable: a pair whose directory has summary.json is skipped; an interrupted one resumes "
      "from\n"
      "its checkpoint when its config is unchanged, and is wiped and rerun otherwise. "
      "SIGINT/SIGTERM\n"
      "stop the running pairs (their checkpoints stay) and write the tables.\n"
      "\n"
      "Exit codes: 0 every selected pair finished, 2 bad input, 3 some pair failed or is locked "
      "by\n"
      "another match-batch, 128+signal when stopped by a signal.\n");
}

std::vector<std::string> SplitCommas(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// `match` beside this executable (/proc/self/exe), or in the same directory as argv[0].
std::string DefaultMatchProgram(const char* argv0) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) self = fs::absolute(argv0);
  return (self.parent_path() / "match").string();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace libmatch;
  namespace fs = std::filesystem;
  std::string manifest_path, output, config_override;
  bool collect_only = false, quiet = false;
  BatchOptions options;
  options.match_program = DefaultMatchProgram(argv[0]);
  try {
    for (CommandLine args(argc, argv); args.Next();) {
      const std::string arg = args.arg();
      auto integer = [&](const std::string& text) { return ParseInt(text, arg, 0); };
      if (arg == "--help" || arg == "-h") {
        PrintUsage(stdout);
        return kExitOk;
      } else if (arg == "--manifest") {
        manifest_path = args.Value();
      } else if (arg == "--data-root") {
        options.data_root = args.Value();
      } else if (arg == "--output") {
        output = args.Value();
      } else if (arg == "--jobs") {
        options.jobs = integer(args.Value());
        if (options.jobs < 1) throw InputError("--jobs must be ≥ 1");
      } else if (arg == "--shard") {
        options.shard = ParseShard(args.Value());
      } else if (arg == "--only") {
        for (const std::string& n : SplitCommas(args.Value())) options.only.push_back(n);
      } else if (arg == "--limit") {
        options.limit = integer(args.Value());
        if (options.limit < 0) throw InputError("--limit must be ≥ 0");
      } else if (arg == "--collect-only") {
        collect_only = true;
      } else if (arg == "--config") {
        config_override = args.Value();
      } else if (arg == "--set") {
        options.overrides.push_back(args.Value());
      } else if (arg == "--match") {
        options.match_program = args.Value();
      } else if (arg == "--quiet") {
        quiet = true;
      } else {
        throw InputError("unknown argument '" + arg + "' (see match-batch --help)");
      }
    }
    if (manifest_path.empty())
      throw InputError("--manifest FILE is required (see match-batch --help)");
    if (!collect_only && options.data_root.empty())
      throw InputError(
          "--data-root DIR is required (the manifest's data paths are relative to it)");
    BatchManifest manifest = LoadBatchManifest(manifest_path);
    if (!config_override.empty()) {
      if (!fs::is_regular_file(config_override))
        throw InputError("--config " + config_override + ": no such file");
      for (BatchPair& pair : manifest.pairs)
        pair.config = fs::absolute(config_override).lexically_normal().string();
    }
    options.output_directory =
        output.empty() ? "out/batch/" + fs::path(manifest_path).stem().string() : output;
    options.log = quiet ? nullptr : stderr;
    const std::string title = fs::path(manifest_path).stem().string() +
                              (manifest.description.empty() ? "" : ": " + manifest.description);

    int exit_code = kExitOk;
    if (!collect_only) {
      options.stop = StopOnSignals();
      const BatchRunResult r = RunBatch(manifest, options);
      std::printf(
          "%zu pair(s) selected: %d finished now, %d finished before, %d failed, %d busy%s\n",
          r.outcomes.size(), r.finished, r.skipped, r.failed, r.busy, r.stopped ? ", stopped" : "");
      if (r.stopped)
        exit_code = 128 + (StopSignal() ? StopSignal() : SIGTERM);
      else if (r.failed > 0 || r.busy > 0)
        exit_code = kExitSolveFailed;
    }
    const std::vector<CollectedPair> rows = CollectBatch(manifest, options.output_directory);
    WriteCollected(rows, options.output_directory, title);
    int finished = 0;
    for (const CollectedPair& row : rows) finished += row.status == "finished";
    std::printf("collected %d of %zu pairs: %s/collected.csv, collected.md\n", finished,
                rows.size(), options.output_directory.c_str());
    return exit_code;
  } catch (const InputError& e) {
    std::fprintf(stderr, "match-batch: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "match-batch: error: %s\n", e.what());
    return kExitBadInput;
  }
}
