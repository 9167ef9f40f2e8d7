#include "libmatch/driver/batch.h"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

#include "libmatch/driver/match_pipeline.h"
#include "libmatch/util/atomic_file.h"
#include "libmatch/util/error.h"
#include "libmatch/util/json_writer.h"

namespace libmatch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kBatchConfig = "batch_config.yaml";
constexpr const char* kBatchStatus = "batch_status.json";
constexpr const char* kMatchLog = "match.log";

std::string Join(const std::string& dir, const char* name) {
  return (fs::path(dir) / name).string();
}

// The resolved config as `match` will write it, with the thread count made irrelevant.
std::string ComparableConfig(MatchConfig c) {
  c.threads = 0;
  c.solver.threads = 0;
  return ConfigToYaml(c);
}

// "iteration N" from a checkpoint's header (-1 when unreadable); for the log only.
int CheckpointIteration(const std::string& path) {
  std::ifstream in(path);
  std::string key;
  int value = -1;
  for (int line = 0; line < 6 && in >> key; ++line) {
    if (key == "iteration") {
      in >> value;
      return value;
    }
    in.ignore(1 << 20, '\n');
  }
  return -1;
}

std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    const size_t cr = line.find_last_of('\r');  // progress lines rewritten in place
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

bool SetsThreads(const std::vector<std::string>& overrides) {
  for (const std::string& o : overrides)
    if (o.rfind("threads=", 0) == 0) return true;
  return false;
}

// An exclusive, non-blocking lock on <output>/.locks/<name>.lock; -1 when another process has it.
int LockPair(const std::string& output, const std::string& name) {
  const fs::path dir = fs::path(output) / ".locks";
  fs::create_directories(dir);
  const std::string path = (dir / (name + ".lock")).string();
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path + ": cannot create lock file: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

std::string Now() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buf;
}

void WriteStatus(const std::string& dir, const PairOutcome& o, int threads) {
  JsonWriter j;
  j.BeginObject();
  j.Field("name", o.name).Field("action", PairActionName(o.action)).Field("exit_code", o.exit_code);
  j.Field("seconds", o.seconds).Field("threads", threads).Field("ended", Now());
  j.EndObject();
  WriteFileAtomically(Join(dir, kBatchStatus), [&](std::ostream& out) { out << j.str() << "\n"; });
}

struct Running {
  size_t slot;  // index into the selection
  Clock::time_point start;
};

}  // namespace

const char* PairActionName(PairAction action) {
  switch (action) {
    case PairAction::kSkip:
      return "skip";
    case PairAction::kResume:
      return "resume";
    case PairAction::kRestart:
      return "restart";
    case PairAction::kStart:
      return "start";
    case PairAction::kBusy:
      return "busy";
  }
  return "?";
}

int AvailableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  return std::max(1u, std::thread::hardware_concurrency());
}

PairPlan PlanPair(int position, const MatchConfig& config) {
  PairPlan plan;
  plan.position = position;
  plan.config = config;
  const std::string& dir = config.output_directory;
  const std::string summary = Join(dir, OutputFiles::kSummary);
  const std::string written = Join(dir, OutputFiles::kConfig);
  const std::string checkpoint = Join(dir, OutputFiles::kCheckpoint);
  // The config a previous run of this directory wrote (nullopt: none, or unreadable).
  auto previous = [&]() -> std::optional<MatchConfig> {
    if (!fs::exists(written)) return std::nullopt;
    try {
      return LoadMatchConfig(written);
    } catch (const InputError&) {
      return std::nullopt;
    }
  };
  if (fs::exists(summary)) {
    plan.action = PairAction::kSkip;
    const std::optional<MatchConfig> old = previous();
    plan.reason =
        old && ComparableConfig(*old) != ComparableConfig(config)
            ? "finished, but with another configuration than the manifest's now (delete " + dir +
                  " to rerun it)"
            : "finished earlier";
    return plan;
  }
  if (fs::exists(checkpoint)) {
    const std::optional<MatchConfig> old = previous();
    if (old && ComparableConfig(*old) == ComparableConfig(config)) {
      plan.action = PairAction::kResume;
      plan.config.threads = old->threads;  // the checkpoint belongs to exactly that config
      plan.config.solver.threads = old->solver.threads;
      plan.reason = "interrupted at iteration " + std::to_string(CheckpointIteration(checkpoint));
      return plan;
    }
    plan.action = PairAction::kRestart;
    plan.reason = old ? "the configuration changed since its checkpoint"
                      : "its checkpoint has no readable config.yaml";
    return plan;
  }
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_empty(dir, ec)) {
    plan.action = PairAction::kRestart;
    plan.reason = "an unfinished run without checkpoint";
    return plan;
  }
  plan.action = PairAction::kStart;
  return plan;
}

std::vector<int> SelectPairs(const BatchManifest& manifest, const BatchOptions& options) {
  const int n = static_cast<int>(manifest.pairs.size());
  std::vector<int> positions = ShardPositions(n, options.shard);
  if (!options.only.empty()) {
    for (const std::string& name : options.only) {
      const bool known = std::any_of(manifest.pairs.begin(), manifest.pairs.end(),
                                     [&](const BatchPair& p) { return p.name == name; });
      if (!known) throw InputError("--only " + name + ": no such pair in " + manifest.path);
    }
    std::vector<int> kept;
    for (const int k : positions)
      if (std::find(options.only.begin(), options.only.end(), manifest.pairs[k].name) !=
          options.only.end())
        kept.push_back(k);
    positions = kept;
  }
  if (options.limit >= 0 && static_cast<int>(positions.size()) > options.limit)
    positions.resize(options.limit);
  return positions;
}

BatchRunResult RunBatch(const BatchManifest& manifest, const BatchOptions& options) {
  if (options.jobs < 1) throw InputError("--jobs must be ≥ 1");
  if (options.data_root.empty()) throw InputError("the data root (--data-root) is required");
  if (!fs::is_directory(options.data_root))
    throw InputError("--data-root " + options.data_root + ": not a directory");
  if (::access(options.match_program.c_str(), X_OK) != 0)
    throw InputError("the match program " + options.match_program +
                     " is not executable (build it, or pass --match)");
  const int cores = options.cores > 0 ? options.cores : AvailableCores();
  const int threads_per_run = std::max(1, cores / options.jobs);
  std::FILE* log = options.log;

  // Resolve and check everything before the first run.
  const std::vector<int> selection = SelectPairs(manifest, options);
  std::vector<MatchConfig> configs;
  for (const int k : selection) {
    const BatchPair& pair = manifest.pairs[k];
    MatchConfig c = ResolveBatchPair(manifest, pair, options.data_root, options.output_directory,
                                     options.overrides);
    CheckPairFiles(manifest, pair, c);
    if (options.jobs > 1 && !SetsThreads(pair.overrides) && !SetsThreads(options.overrides))
      c.threads = c.solver.threads = threads_per_run;
    configs.push_back(std::move(c));
  }
  fs::create_directories(options.output_directory);

  BatchRunResult result;
  result.outcomes.resize(selection.size());
  std::vector<PairPlan> plans(selection.size());
  std::vector<int> locks(selection.size(), -1);
  std::deque<size_t> queue;
  const size_t total = selection.size();
  auto say = [&](size_t slot, const std::string& text) {
    if (log) {
      std::fprintf(log, "[%zu/%zu] %s: %s\n", slot + 1, total,
                   manifest.pairs[selection[slot]].name.c_str(), text.c_str());
      std::fflush(log);
    }
  };
  // Locks pair s and plans it; false (lock released) when it is busy or has nothing to do.
  auto claim = [&](size_t s, const std::string& skip_note) {
    PairOutcome& o = result.outcomes[s];
    locks[s] = LockPair(options.output_directory, o.name);
    if (locks[s] < 0) {
      o.action = PairAction::kBusy;
      ++result.busy;
      say(s, "busy (another match-batch is running it)");
      return false;
    }
    plans[s] = PlanPair(selection[s], configs[s]);
    o.action = plans[s].action;
    if (o.action != PairAction::kSkip) return true;
    ++result.skipped;
    say(s, "skipped: " + plans[s].reason + skip_note);
    ::close(locks[s]);
    locks[s] = -1;
    return false;
  };
  for (size_t s = 0; s < selection.size(); ++s) {
    result.outcomes[s].name = manifest.pairs[selection[s]].name;
    if (!claim(s, "")) continue;
    queue.push_back(s);
    // Claimed again only when it starts, so that batches running side by side on the same output
    // (a second terminal, two machines on a shared disk) split the remaining pairs between them.
    ::close(locks[s]);
    locks[s] = -1;
  }

  std::map<pid_t, Running> running;
  std::vector<bool> retried(selection.size(), false);
  auto launch = [&](size_t s) {
    PairPlan& plan = plans[s];
    const std::string& dir = plan.config.output_directory;
    if (plan.action == PairAction::kRestart) fs::remove_all(dir);
    fs::create_directories(dir);
    fs::remove(Join(dir, kBatchStatus));
    const std::string config_file = Join(dir, kBatchConfig);
    WriteFileAtomically(config_file, [&](std::ostream& out) { out << ConfigToYaml(plan.config); });
    const std::string log_file = Join(dir, kMatchLog);
    const int fd = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError(log_file + ": cannot open: " + std::strerror(errno));
    const std::string header =
        "== match-batch " + std::string(PairActionName(plan.action)) + " " + Now() + "\n";
    if (::write(fd, header.data(), header.size()) < 0) { /* the log header is a courtesy */
    }
    std::vector<std::string> args = {options.match_program, "--config", config_file};
    if (plan.action == PairAction::kResume) args.push_back("--resume");
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
    if (pid == 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::execv(argv[0], argv.data());
      const std::string msg =
          "match-batch: cannot run " + args[0] + ": " + std::strerror(errno) + "\n";
      if (::write(STDERR_FILENO, msg.data(), msg.size()) < 0) {
      }
      ::_exit(127);
    }
    ::close(fd);
    running[pid] = Running{s, Clock::now()};
    result.outcomes[s].ran = true;
    say(s, std::string(plan.action == PairAction::kResume    ? "resuming (" + plan.reason + ")"
                       : plan.action == PairAction::kRestart ? "restarting (" + plan.reason + ")"
                                                             : "starting") +
               ", " + (plan.config.threads > 0 ? std::to_string(plan.config.threads) : "all") +
               " threads, log " + log_file);
  };

  bool stopping = false;
  while (!queue.empty() || !running.empty()) {
    if (!stopping && options.stop && *options.stop) {
      stopping = true;
      result.stopped = true;
      if (log)
        std::fprintf(log,
                     "stopping: terminating %zu running pair(s); they keep their checkpoints\n",
                     running.size());
      for (const auto& [pid, r] : running) ::kill(pid, SIGTERM);
    }
    while (!stopping && running.size() < static_cast<size_t>(options.jobs) && !queue.empty()) {
      const size_t s = queue.front();
      queue.pop_front();
      // Not held yet (a retry keeps its lock): claim it, and look again at what it needs.
      if (locks[s] < 0 && !claim(s, " (by another match-batch)")) continue;
      try {
        launch(s);
      } catch (const std::exception& e) {  // e.g. a full disk: this pair fails, the others go on
        result.outcomes[s].exit_code = 1;
        ++result.failed;
        say(s, std::string("FAILED to start: ") + e.what());
        ::close(locks[s]);
        locks[s] = -1;
      }
    }
    if (stopping) queue.clear();
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));  // stays responsive to `stop`
      continue;
    }
    if (pid < 0) throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const size_t s = it->second.slot;
    const double seconds = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    running.erase(it);
    PairOutcome& o = result.outcomes[s];
    const PairPlan& plan = plans[s];
    const std::string& dir = plan.config.output_directory;
    const bool stop_seen = stopping || (options.stop && *options.stop);
    o.seconds += seconds;
    o.exit_code = WIFEXITED(status)     ? WEXITSTATUS(status)
                  : WIFSIGNALED(status) ? -WTERMSIG(status)
                                        : 1;
    if (o.exit_code == 0 && !fs::exists(Join(dir, OutputFiles::kSummary))) o.exit_code = 1;
    // A checkpoint the resumed run cannot use (damaged, another version): retry once from scratch.
    if (o.exit_code == kExitBadInput && plan.action == PairAction::kResume && !retried[s] &&
        !stop_seen) {
      retried[s] = true;
      say(s, "resume refused (" + LastLine(Join(dir, kMatchLog)) + "); restarting from scratch");
      plans[s].action = PairAction::kRestart;
      queue.push_front(s);
      continue;
    }
    WriteStatus(dir, o, plan.config.threads);
    char took[64];
    std::snprintf(took, sizeof took, "%.1f s", seconds);
    if (o.exit_code == 0) {
      ++result.finished;
      say(s, std::string("finished in ") + took);
    } else if (o.exit_code < 0 && stop_seen) {
      say(s, std::string("stopped after ") + took + " (resumable)");
    } else {
      ++result.failed;
      say(s, "FAILED (exit " + std::to_string(o.exit_code) + ") after " + took + ": " +
                 LastLine(Join(dir, kMatchLog)));
    }
    ::close(locks[s]);
    locks[s] = -1;
  }
  for (const int fd : locks)
    if (fd >= 0) ::close(fd);
  return result;
}

}  // namespace libmatch
