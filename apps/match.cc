// match --config FILE [--set key.path=value ...] [--output DIR] [--resume] [--quiet]
// Runs the elastic correspondence of a mesh pair as the configuration describes.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "libmatch/driver/config.h"
#include "libmatch/driver/match_pipeline.h"
#include "libmatch/util/command_line.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parse.h"
#include "libmatch/util/reuse_freed_memory.h"
#include "libmatch/util/stop_signal.h"

namespace {

void PrintUsage(std::FILE* out) {
  std::fprintf(
      out,
      "usage: match --config FILE [--set key.path=value ...] [--output DIR] [--resume] [--quiet]\n"
      "\n"
      "Computes a dense correspondence between two triangle meshes by elastic matching\n"
      "(Ezuz et al. 2019): the source deforms as a thin shell onto the target while the map is\n"
      "projected exactly; the bijective model adds the reverse deformation and reversibility.\n"
      "\n"
      "  --config FILE     YAML configuration (see below); paths in it are relative to it\n"
      "  --set K=V         override one field, e.g. --set energy.eta=0.1 --set iterations.max=50\n"
      "  --output DIR      output directory (overrides output.directory)\n"
      "  --resume          continue from DIR/checkpoint.txt (same config); an error when absent\n"
      "  --quiet           no progress output\n"
      "\n"
      "Outputs in the output directory: map.txt (P: one 'face b0 b1 b2' row per source\n"
      "vertex), map_reverse.txt (Q, bijective), initial_map*.txt, deformed_source.obj (Y),\n"
      "deformed_target.obj (Ỹ), remeshed_target.obj (P X̃ on the source mesh), config.yaml\n"
      "(resolved), log.csv/log.json (per iteration), summary.json, checkpoint.txt.\n"
      "\n"
      "SIGINT/SIGTERM stop the run after the current iteration with a checkpoint (--resume\n"
      "continues it); the program then ends by that signal.\n"
      "\n"
      "Exit codes: 0 success, 2 bad input (files, config, options), 3 the optimisation failed\n"
      "(iterations.max_failed_steps rejected steps in a row).\n"
      "\n%s",
      libmatch::ConfigReference().c_str());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace libmatch;
  ReuseFreedMemory();  // every step frees and rebuilds its Ceres problem
  std::string config_path, output;
  bool output_given = false;
  std::vector<std::string> overrides;
  RunOptions options;
  try {
    for (CommandLine args(argc, argv); args.Next();) {
      const std::string arg = args.arg();
      if (arg == "--help" || arg == "-h") {
        PrintUsage(stdout);
        return kExitOk;
      } else if (arg == "--config") {
        config_path = args.Value();
      } else if (arg == "--set") {
        overrides.push_back(args.Value());
      } else if (arg == "--output") {
        output = args.Value();
        output_given = true;
      } else if (arg == "--resume") {
        options.resume = true;
      } else if (arg == "--quiet") {
        options.progress = nullptr;
      } else {
        std::fprintf(stderr, "match: unknown argument '%s' (see match --help)\n", arg.c_str());
        return kExitBadInput;
      }
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "match: error: %s\n", e.what());
    return kExitBadInput;
  }
  if (config_path.empty()) {
    std::fprintf(stderr, "match: --config FILE is required (see match --help)\n");
    return kExitBadInput;
  }
  if (output_given && output.empty()) {
    std::fprintf(stderr, "match: --output needs a directory name, got ''\n");
    return kExitBadInput;
  }
  options.stop = StopOnSignals();
  try {
    // Tests of the failed-step rule (exit code 3): every deformation step from iteration N on
    // fails.
    if (const char* n = std::getenv("LIBMATCH_TEST_FAIL_STEPS_FROM")) {
      const int from = ParseInt(n, "LIBMATCH_TEST_FAIL_STEPS_FROM", 1);
      options.inject_step_failure = [from](int iteration) { return iteration >= from; };
    }
    MatchConfig config = LoadMatchConfig(config_path, overrides);
    if (!output.empty())
      config.output_directory = std::filesystem::absolute(output).lexically_normal().string();
    if (!config.progress) options.progress = nullptr;
    const RunSummary summary = RunMatch(config, options);
    if (const int sig = StopSignal()) {
      std::fprintf(stderr, "match: stopped by signal %d after iteration %d; resume with --resume\n",
                   sig, summary.iterations);
      std::signal(sig, SIG_DFL);
      std::raise(sig);  // end as the signal would have, so callers (match-batch) see it
    }
    std::printf("%s after %d iterations in %.1f s; E %.6e -> %.6e\nresults in %s/\n",
                summary.stop_reason.c_str(), summary.iterations, summary.seconds,
                summary.initial.total, summary.final.total, summary.output_directory.c_str());
    return kExitOk;
  } catch (const InputError& e) {
    std::fprintf(stderr, "match: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const SolveError& e) {
    std::fprintf(stderr, "match: optimisation failed: %s\n", e.what());
    return kExitSolveFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "match: error: %s\n", e.what());
    return kExitBadInput;
  }
}
