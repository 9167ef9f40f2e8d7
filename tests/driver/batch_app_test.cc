// The match-batch program (options, exit codes, --collect-only) and scripts/slurm-array.sh, run
// against a stand-in for sbatch that records the job scripts, which the test then executes as
// the array tasks and the collect step would run on a cluster.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "batch_test_pairs.h"
#include "libmatch/driver/batch_results.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

namespace fs = std::filesystem;
using testing::Read;
using testing::TinyBatch;
using testing::Write;

struct Result {
  int exit_code;
  std::string output;
};

Result RunCommand(const std::string& command) {
  Result r{-1, ""};
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) r.output += buf;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kBatch = std::string(LIBMATCH_BINARY_DIR) + "/bin/match-batch";

TEST(MatchBatchApp, HelpAndBadOptions) {
  Result r = RunCommand(kBatch + " --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* s : {"--manifest", "--shard i/N", "0-based", "--collect-only", "Exit codes"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s;
  const TinyBatch b("batch_app_options");
  const std::string m = " --manifest " + b.manifest_path;
  struct Case {
    std::string args, expected;
  };
  for (const Case& c : std::vector<Case>{
           {"", "--manifest FILE is required"},
           {m, "--data-root DIR is required"},
           {m + " --data-root " + b.data + " --shard 2/2", "0 ≤ i < N"},
           {m + " --data-root " + b.data + " --jobs 0", "--jobs must be ≥ 1"},
           {m + " --data-root " + b.data + " --jobs two", "--jobs: expected an integer"},
           {m + " --data-root " + b.dir + "/nothing", "not a directory"},
           {m + " --data-root " + b.data + " --only zzz", "--only zzz: no such pair"},
           {m + " --data-root " + b.data + " --match /nonexistent/match", "is not executable"},
           {m + " --data-root " + b.data + " --frobnicate", "unknown argument '--frobnicate'"},
           {" --manifest " + b.dir + "/absent.yaml --data-root " + b.data,
            "cannot open manifest"}}) {
    r = RunCommand(kBatch + c.args);
    EXPECT_EQ(r.exit_code, kExitBadInput) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(b.output)) << "nothing may run or be written on bad input";
}

// Two batches started side by side on the same output split the pairs: a pair is claimed when it
// starts, not when the batch starts, and none runs twice.
TEST(MatchBatchApp, SideBySideBatchesShareThePairs) {
  const TinyBatch b("batch_app_side_by_side");
  const std::string run = kBatch + " --manifest " + b.manifest_path + " --output " + b.output +
                          " --data-root " + b.data + " --jobs 1 --set iterations.max=40";
  RunCommand(run + " > " + b.dir + "/first.log 2>&1 & sleep 0.3; " + run + " > " + b.dir +
             "/second.log 2>&1; wait");
  const std::string first = Read(b.dir + "/first.log"), second = Read(b.dir + "/second.log");
  std::printf("first batch:\n%s\nsecond batch:\n%s\n", first.c_str(), second.c_str());
  int started_by_second = 0;
  for (const char* pair : {"a", "b", "c"}) {
    EXPECT_TRUE(fs::exists(b.Pair(pair) + "/summary.json")) << pair;
    const std::string log = Read(b.Pair(pair) + "/match.log");
    size_t runs = 0;
    for (size_t at = log.find("== match-batch"); at != std::string::npos;
         at = log.find("== match-batch", at + 1))
      ++runs;
    EXPECT_EQ(runs, 1u) << pair << " ran " << runs << " times";
    started_by_second += second.find(std::string("] ") + pair + ": starting") != std::string::npos;
  }
  EXPECT_GE(started_by_second, 1) << "the second batch found every pair claimed";
}

TEST(MatchBatchApp, RunsAShardAndCollectsOnlyOnRequest) {
  const TinyBatch b("batch_app_run");
  const std::string common = kBatch + " --manifest " + b.manifest_path + " --output " + b.output;
  // Shard 1 of 2 is the pair at position 1 (b) only.
  Result r = RunCommand(common + " --data-root " + b.data + " --shard 1/2 --set iterations.max=2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[1/1] b: starting"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("collected 1 of 3 pairs"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(b.Pair("b") + "/summary.json"));
  EXPECT_FALSE(fs::exists(b.Pair("a")));
  EXPECT_EQ(ReadSummaryJson(b.Pair("b") + "/summary.json").iterations, 2);

  // --config replaces every pair's config: a with 1 iteration.
  Write(b.dir + "/one.yaml",
        "model: bijective\ninitial_map: {method: nearest}\niterations: {max: 1}\n"
        "output: {panel: false}\n");
  r = RunCommand(common + " --data-root " + b.data + " --only a --config " + b.dir + "/one.yaml");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ReadSummaryJson(b.Pair("a") + "/summary.json").iterations, 1);
  EXPECT_EQ(ReadSummaryJson(b.Pair("a") + "/summary.json").model, "bijective");
  r = RunCommand(common + " --data-root " + b.data + " --config " + b.dir + "/absent.yaml");
  EXPECT_EQ(r.exit_code, kExitBadInput);
  EXPECT_NE(r.output.find("absent.yaml: no such file"), std::string::npos) << r.output;
  fs::remove_all(b.Pair("a"));

  // --collect-only needs no data root and runs nothing.
  fs::remove(b.output + "/collected.csv");
  r = RunCommand(common + " --collect-only");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(b.Pair("a")));
  const std::string csv = Read(b.output + "/collected.csv");
  EXPECT_NE(csv.find("\na,g,not run,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nb,g,finished,injective,lm,162,162,2,"), std::string::npos) << csv;
  EXPECT_NE(Read(b.output + "/collected.md").find("1 of 3 pairs finished"), std::string::npos);
}

TEST(SlurmArrayScript, SubmitsOneTaskPerShardAndACollectStep) {
  const TinyBatch b("batch_slurm");
  const std::string jobs = b.dir + "/jobs";
  fs::create_directories(jobs);
  // Stand-in for sbatch: saves the job script (stdin) and the options, prints a job id.
  const std::string fake =
      Write(jobs + "/sbatch",
            "#!/usr/bin/env bash\n"
            "d=$(dirname \"$0\"); n=$(( $(ls \"$d\" | grep -c '\\.sh$') + 1 ))\n"
            "cat > \"$d/job-$n.sh\"; printf '%s\\n' \"$@\" > \"$d/job-$n.args\"; echo \"10$n\"\n");
  fs::permissions(fake, fs::perms::owner_all);
  const std::string script = std::string(LIBMATCH_SOURCE_DIR) + "/scripts/slurm-array.sh";
  // The build folder under test, which need not be build/ (LIBMATCH_BUILD tells the script).
  Result r = RunCommand("LIBMATCH_BUILD=" + std::string(LIBMATCH_BINARY_DIR) + " SBATCH=" + fake +
                        " bash " + script + " " + b.manifest_path + " " + b.data + " " + b.output +
                        " 2 --set iterations.max=2 -- --partition=test");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("submitted array job 101 (2 shards) and collect job 102"),
            std::string::npos)
      << r.output;
  const std::string array_args = Read(jobs + "/job-1.args"),
                    collect_args = Read(jobs + "/job-2.args");
  EXPECT_NE(array_args.find("--array=0-1\n"), std::string::npos) << array_args;
  EXPECT_NE(array_args.find("--partition=test\n"), std::string::npos) << array_args;
  EXPECT_NE(collect_args.find("--dependency=afterany:101\n"), std::string::npos) << collect_args;

  // Run the array tasks as Slurm would (ids 0 and 1 of 2), then the collect step.
  for (const int task : {0, 1}) {
    r = RunCommand("SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                   " SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=2 "
                   "SLURM_CPUS_PER_TASK=1 bash " +
                   jobs + "/job-1.sh");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("shard " + std::to_string(task) + "/2"), std::string::npos) << r.output;
    // Shard 0 has positions 0 and 2 (a, c), shard 1 position 1 (b).
    EXPECT_EQ(r.output.find("] b: starting") != std::string::npos, task == 1) << r.output;
    EXPECT_EQ(r.output.find("] a: starting") != std::string::npos, task == 0) << r.output;
  }
  r = RunCommand("bash " + jobs + "/job-2.sh");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::vector<CollectedPair> rows = CollectBatch(b.manifest, b.output);
  for (const CollectedPair& row : rows) EXPECT_EQ(row.status, "finished") << row.name;
  EXPECT_NE(Read(b.output + "/collected.md").find("3 of 3 pairs finished"), std::string::npos);
}

}  // namespace
}  // namespace libmatch
