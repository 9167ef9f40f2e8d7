#include "libmatch/driver/match_pipeline.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "libmatch/driver/checkpoint.h"
#include "libmatch/driver/config_inputs.h"
#include "libmatch/driver/fold_repair.h"
#include "libmatch/driver/initial_maps.h"
#include "libmatch/driver/level_config.h"
#include "libmatch/eval/ground_truth_files.h"
#include "libmatch/eval/map_evaluation.h"
#include "libmatch/mesh/map_io.h"
#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/mesh_validation.h"
#include "libmatch/multiscale/mesh_hierarchy.h"
#include "libmatch/multiscale/prolongation.h"
#include "libmatch/util/atomic_file.h"
#include "libmatch/util/error.h"
#include "libmatch/util/json_writer.h"
#include "libmatch/visual/normal_transfer.h"
#include "libmatch/visual/panel.h"
#include "libmatch/visual/planar_uv.h"
#include "libmatch/visual/texture.h"
#include "libmatch/visual/texture_transfer.h"

namespace libmatch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string Join(const std::string& dir, const char* name) {
  return (fs::path(dir) / name).string();
}

// One line per iteration; on a terminal the line is rewritten in place.
class Progress {
 public:
  Progress(std::FILE* out, int max_iterations)
      : out_(out), tty_(out && isatty(fileno(out))), max_(max_iterations), start_(Clock::now()) {}
  void Report(const IterationRecord& r, int done_before) {
    if (!out_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const int done = r.iteration - done_before;
    const double eta = done > 0 ? elapsed / done * (max_ - r.iteration) : 0.0;
    std::fprintf(out_,
                 "%siter %4d/%d  E %.6e  beta %.3g  P-changed %5d  Q-changed %5d  %5.2f s/it  ETA "
                 "≤ %.0f s%s%s",
                 tty_ ? "\r" : "", r.iteration, max_, r.total, r.beta, r.p_changed, r.q_changed,
                 done > 0 ? elapsed / done : 0.0, eta, r.rejected ? "  [step rejected]" : "",
                 tty_ ? "\033[K" : "\n");
    std::fflush(out_);
  }
  void Finish() {
    if (out_ && tty_) std::fputs("\n", out_);
  }

 private:
  std::FILE* out_;
  bool tty_;
  int max_;
  Clock::time_point start_;
};

void AddEnergies(JsonWriter& j, const char* key, const StepEnergies& e) {
  j.Key(key).BeginObject();
  j.Field("membrane", e.membrane).Field("bending", e.bending).Field("mismatch", e.mismatch);
  j.Field("reversibility", e.reversibility).Field("fold", e.fold).Field("landmarks", e.landmarks);
  j.Field("curvature_alignment", e.curvature_alignment);
  j.Field("total", e.total).Field("admissible_edges", e.admissible_edges);
  j.EndObject();
}

void AddRecord(JsonWriter& j, const IterationRecord& r, int level = -1) {
  j.BeginObject();
  if (level >= 0) j.Field("level", level);
  j.Field("iteration", r.iteration)
      .Field("beta", r.beta)
      .Field("gamma", r.gamma)
      .Field("eta", r.eta);
  j.Field("total", r.total);
  AddEnergies(j, "forward", r.forward);
  AddEnergies(j, "backward", r.backward);
  j.Field("seconds_p", r.seconds_p).Field("seconds_y", r.seconds_y);
  j.Field("seconds_q", r.seconds_q).Field("seconds_ytilde", r.seconds_ytilde);
  j.Field("p_changed", r.p_changed).Field("q_changed", r.q_changed);
  j.Field("y_solver_iterations", r.y_solver_iterations)
      .Field("ytilde_solver_iterations", r.ytilde_solver_iterations);
  j.Field("y_held_back", r.y_held_back).Field("ytilde_held_back", r.ytilde_held_back);
  j.Field("p_held_back", r.p_held_back).Field("q_held_back", r.q_held_back);
  j.Field("rejected", r.rejected);
  if (!r.message.empty()) j.Field("message", r.message);
  for (const auto& [key, d] : {std::pair{"diagnostics", &r.diagnostics},
                               std::pair{"diagnostics_rev", &r.diagnostics_reverse}})
    if (*d) {
      j.Key(key).BeginObject();
      j.Field("curvature_error", (*d)->curvature_error).Field("flipped", (*d)->flipped_triangles);
      j.Field("degenerate", (*d)->degenerate_triangles)
          .Field("area_distortion", (*d)->area_distortion_mean);
      if ((*d)->flipped_large_triangles >= 0)  // unknown on rows resumed from older logs
        j.Field("flipped_large", (*d)->flipped_large_triangles);
      j.EndObject();
    }
  j.EndObject();
}

// The diagnostics columns of log.csv: empty on iterations without diagnostics. The large flips
// came later (kLargeFlipColumns, after the fold guard's), then the projection guard's counts:
// columns are only appended, so the earlier ones keep their positions and older logs still resume.
constexpr const char* kDiagnosticsColumns =
    "curvature_error,flipped,degenerate,area_distortion,curvature_error_rev,flipped_rev,degenerate_"
    "rev,area_distortion_rev";
constexpr const char* kLargeFlipColumns = "flipped_large,flipped_large_rev";

std::string DiagnosticsCells(const std::optional<MapDiagnostics>& d) {
  if (!d) return ",,,";
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.10g,%d,%d,%.10g", d->curvature_error, d->flipped_triangles,
                d->degenerate_triangles, d->area_distortion_mean);
  return buf;
}

std::string LargeFlipCell(const std::optional<MapDiagnostics>& d) {
  return d && d->flipped_large_triangles >= 0 ? std::to_string(d->flipped_large_triangles)
                                              : std::string();
}

// Inverse of DiagnosticsCells on the four cells from cells[first] (absent when empty).
std::optional<MapDiagnostics> ParseDiagnostics(const std::vector<std::string>& cells,
                                               size_t first) {
  if (cells.size() < first + 4 || cells[first].empty()) return std::nullopt;
  MapDiagnostics d;
  d.curvature_error = std::stod(cells[first]);
  d.flipped_triangles = std::stoi(cells[first + 1]);
  d.degenerate_triangles = std::stoi(cells[first + 2]);
  d.area_distortion_mean = std::stod(cells[first + 3]);
  return d;
}

// The iteration log: one record per outer iteration and the level it ran at (0 for single-level
// runs).
struct RunLog {
  std::vector<IterationRecord> records;
  std::vector<int> levels;
  void Add(const IterationRecord& r, int level) {
    records.push_back(r);
    levels.push_back(level);
  }
  void Truncate(size_t rows) {
    records.resize(std::min(rows, records.size()));
    levels.resize(records.size());
  }
};

void WriteLogs(const std::string& dir, const RunLog& run_log) {
  const std::vector<IterationRecord>& log = run_log.records;
  WriteFileAtomically(Join(dir, OutputFiles::kLogCsv), [&](std::ostream& out) {
    out << "iteration,beta,gamma,eta,total,membrane,bending,mismatch,reversibility,"
           "membrane_rev,bending_rev,mismatch_rev,reversibility_rev,admissible_edges,admissible_"
           "edges_rev,"
           "seconds_p,seconds_y,seconds_q,seconds_ytilde,p_changed,q_changed,y_iterations,ytilde_"
           "iterations,rejected,level,"
        << kDiagnosticsColumns << ",y_held_back,ytilde_held_back," << kLargeFlipColumns
        << ",p_held_back,q_held_back\n";
    char buf[1024];
    for (size_t i = 0; i < log.size(); ++i) {
      const IterationRecord& r = log[i];
      std::snprintf(
          buf, sizeof buf,
          "%d,%.10g,%.10g,%.10g,%.12g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%d,"
          "%.6f,%.6f,%.6f,%.6f,%d,%d,%d,%d,%d,%d,",
          r.iteration, r.beta, r.gamma, r.eta, r.total, r.forward.membrane, r.forward.bending,
          r.forward.mismatch, r.forward.reversibility, r.backward.membrane, r.backward.bending,
          r.backward.mismatch, r.backward.reversibility, r.forward.admissible_edges,
          r.backward.admissible_edges, r.seconds_p, r.seconds_y, r.seconds_q, r.seconds_ytilde,
          r.p_changed, r.q_changed, r.y_solver_iterations, r.ytilde_solver_iterations,
          r.rejected ? 1 : 0, run_log.levels[i]);
      out << buf << DiagnosticsCells(r.diagnostics) << ","
          << DiagnosticsCells(r.diagnostics_reverse) << "," << r.y_held_back << ","
          << r.ytilde_held_back << "," << LargeFlipCell(r.diagnostics) << ","
          << LargeFlipCell(r.diagnostics_reverse) << "," << r.p_held_back << "," << r.q_held_back
          << "\n";
    }
  });
  JsonWriter j;
  j.BeginArray();
  for (size_t i = 0; i < log.size(); ++i) AddRecord(j, log[i], run_log.levels[i]);
  j.EndArray();
  WriteFileAtomically(Join(dir, OutputFiles::kLogJson), [&](std::ostream& out) { out << j.str(); });
}

// Reads the iteration log back with each row's level (for --resume, so the final log covers the
// whole run).
RunLog ReadLogCsv(const std::string& path) {
  RunLog log;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return log;
  // log.csv is written atomically, so a row that does not parse means the file was edited or
  // comes from another version: refuse to resume rather than silently drop the rows after it.
  auto bad_row = [&](int number) {
    return InputError(path + ": line " + std::to_string(number) +
                      " is not an iteration row of this version's log; cannot resume");
  };
  for (int number = 2; std::getline(in, line); ++number) {
    IterationRecord r;
    int rejected = 0;
    if (std::sscanf(line.c_str(),
                    "%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%d,%d,%lf,%lf,%lf,%lf,%d,%"
                    "d,%d,%d,%d",
                    &r.iteration, &r.beta, &r.gamma, &r.eta, &r.total, &r.forward.membrane,
                    &r.forward.bending, &r.forward.mismatch, &r.forward.reversibility,
                    &r.backward.membrane, &r.backward.bending, &r.backward.mismatch,
                    &r.backward.reversibility, &r.forward.admissible_edges,
                    &r.backward.admissible_edges, &r.seconds_p, &r.seconds_y, &r.seconds_q,
                    &r.seconds_ytilde, &r.p_changed, &r.q_changed, &r.y_solver_iterations,
                    &r.ytilde_solver_iterations, &rejected) != 24)
      throw bad_row(number);
    r.rejected = rejected != 0;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    try {
      r.diagnostics = ParseDiagnostics(cells, 25);  // after the 24 numbers above and the level
      r.diagnostics_reverse = ParseDiagnostics(cells, 29);
      if (cells.size() > 34) {  // the fold guard's counts
        r.y_held_back = std::stoi(cells[33]);
        r.ytilde_held_back = std::stoi(cells[34]);
      }
      // The large flips; unknown (-1, written back as an empty cell) on the rows of a log from
      // a version without them.
      for (const auto& [d, k] :
           {std::pair{&r.diagnostics, size_t{35}}, std::pair{&r.diagnostics_reverse, size_t{36}}})
        if (*d)
          (*d)->flipped_large_triangles =
              cells.size() > k && !cells[k].empty() ? std::stoi(cells[k]) : -1;
      if (cells.size() > 38) {  // the projection guard's
        r.p_held_back = std::stoi(cells[37]);
        r.q_held_back = std::stoi(cells[38]);
      }
    } catch (const std::logic_error&) {  // std::stod / std::stoi on a cell that is not a number
      throw bad_row(number);
    }
    int level = 0;
    if (cells.size() > 24 && std::sscanf(cells[24].c_str(), "%d", &level) != 1)
      throw bad_row(number);
    log.Add(r, level);
  }
  return log;
}

// Refuses a run whose outputs would overwrite one of its inputs (e.g. source =
// OUT/deformed_source.obj).
void CheckOutputsSpareInputs(const MatchConfig& c) {
  if (c.output_directory.empty())
    throw InputError("the output directory is empty (--output or output.directory)");
  std::error_code ec;
  if (fs::exists(c.output_directory, ec) && !fs::is_directory(c.output_directory, ec))
    throw InputError(c.output_directory + ": the output directory is a file");
  const fs::path dir = fs::weakly_canonical(c.output_directory, ec);
  for (const auto& [field, file] : ConfigInputFiles(c)) {
    if (file.empty()) continue;
    const fs::path in = fs::weakly_canonical(file, ec);
    if (in.parent_path() == dir && OutputFiles::IsOutputName(in.filename().string()))
      throw InputError(field + " " + file + " is an output of this run (in " + c.output_directory +
                       "); copy it elsewhere or choose another --output");
  }
}

// A fresh run into a used directory first removes what an earlier run wrote there, so that the
// directory never mixes two runs (the config.yaml of one, the map of another).
void RemoveEarlierResults(const std::string& dir) {
  std::error_code ec;
  for (const char* name : OutputFiles::All()) fs::remove(Join(dir, name), ec);
  fs::remove_all(Join(dir, "evaluation"), ec);
}

struct Totals {
  double p = 0, y = 0, q = 0, ytilde = 0;
};

// Iterates `matcher` until it is done, a stop is requested, or this invocation's budget
// (options.stop_after, counted in *run_here) is spent. Each record is renumbered by `offset` (the
// iterations of earlier levels), logged with its level, and passed to after_iteration with whether
// the loop stops after it.
void IterateLevel(Matcher& matcher, int level, int offset, int max_iterations,
                  const RunOptions& options, int* run_here, RunLog* log,
                  const std::function<void(const IterationRecord&, bool)>& after_iteration = {}) {
  Progress progress(options.progress, offset + max_iterations);
  const int done_before = offset + matcher.state().iteration;
  auto stop_requested = [&] { return options.stop && *options.stop; };
  while (!matcher.Done() && (options.stop_after < 0 || *run_here < options.stop_after) &&
         !stop_requested()) {
    IterationRecord rec = matcher.Iterate();
    rec.iteration += offset;
    ++*run_here;
    log->Add(rec, level);
    progress.Report(rec, done_before);
    if (after_iteration)
      after_iteration(rec, matcher.Done() || *run_here == options.stop_after || stop_requested());
  }
  progress.Finish();
}

struct LevelSummary {
  int level = 0, source_vertices = 0, target_vertices = 0, iterations = 0;
  std::string stop_reason;
  double seconds_setup =
      0;               // simplification (level 0: of every level) or prolongation onto this level
  double seconds = 0;  // the iterations at this level
  double final_total = 0;  // total energy after the level's last iteration
};

struct MultiscaleOutcome {
  MatchState state;  // on the full meshes (when finished)
  bool finished = false;
  std::string stop_reason;
  int resumed_from_iteration = 0;  // iterations of earlier invocations (--resume)
  std::optional<Matcher::FinalProjectionReport> final_projection;  // config.final_projection
};

// Where a multiscale run keeps its checkpoint and logs.
struct CheckpointFiles {
  std::string dir, checkpoint;
  uint64_t fingerprint = 0;
};

// Both meshes' levels (config.multiscale.levels), simplified keeping the configured landmarks.
struct Hierarchies {
  Hierarchies(const MatchConfig& config, const TriangleMesh& source, const TriangleMesh& target)
      : landmarks(ConfiguredLandmarks(config.initial_map, source, target)),
        sources(source, config.multiscale.levels, Side(landmarks, 0), config.threads,
                config.multiscale.simplification),
        targets(target, config.multiscale.levels, Side(landmarks, 1), config.threads,
                config.multiscale.simplification) {}
  static std::vector<int> Side(const LandmarkPairs& landmarks, int side) {
    std::vector<int> ids;
    for (const auto& [a, b] : landmarks.pairs) ids.push_back(side == 0 ? a : b);
    return ids;
  }
  int top() const { return sources.num_levels() - 1; }  // the full meshes
  // The landmark pairs as vertex ids of level l (landmarks are never collapsed away).
  LandmarkPairs LandmarksAt(int l) const {
    LandmarkPairs at_level;
    const std::vector<int> a = sources.LevelVertices(l, Side(landmarks, 0));
    const std::vector<int> b = targets.LevelVertices(l, Side(landmarks, 1));
    for (size_t i = 0; i < a.size(); ++i) at_level.pairs.emplace_back(a[i], b[i]);
    return at_level;
  }
  LandmarkPairs landmarks;  // full-mesh ids
  MeshHierarchy sources, targets;
};

struct LevelInitialMaps {
  InitialMapPair full;  // on the full meshes (written, evaluated)
  SurfaceMap P, Q;      // on the coarsest level (where matching starts)
};

// The initial maps built on level config.multiscale.initial_level (maps read from files: on the
// full meshes), restricted level by level down to the coarsest and prolonged level by level up to
// the full meshes, so that an initializer need not run at full resolution.
LevelInitialMaps BuildLevelInitialMaps(const MatchConfig& config, const Hierarchies& h) {
  const MeshHierarchy &S = h.sources, &T = h.targets;
  const bool bijective = config.model == MatchModel::kBijective;
  const bool from_files =
      config.initial_map.method == "map_file" || config.initial_map.method == "vertex_map";
  int k = std::min(config.multiscale.initial_level, h.top());
  if (k < 0) {  // auto: the finest level within kInitialLevelVertices (spectral maps at 1K
                //  were far worse than at 5K)
    k = 0;
    for (int l = 0; l <= h.top(); ++l)
      if (std::max(S.mesh(l).num_vertices(), T.mesh(l).num_vertices()) <=
          MultiscaleConfig::kInitialLevelVertices)
        k = l;
  }
  if (from_files) k = h.top();
  LevelInitialMaps maps;
  if (k == h.top()) {
    maps.full = BuildInitialMaps(config, S.mesh(k), T.mesh(k));
  } else {
    maps.full = BuildInitialMaps(config, S.mesh(k), T.mesh(k), h.LandmarksAt(k));
    maps.full.description += ", built on level " + std::to_string(k) + " (" +
                             std::to_string(S.mesh(k).num_vertices()) + " × " +
                             std::to_string(T.mesh(k).num_vertices()) + " vertices) and prolonged";
  }
  const bool with_q = bijective && maps.full.Q.size() > 0;
  maps.P = maps.full.P;
  if (with_q) maps.Q = maps.full.Q;
  for (int l = k - 1; l >= 0; --l) {
    maps.P =
        RestrictMap(S.coarse(l).finer_vertex, T.mesh(l + 1), T.mesh(l), maps.P, config.threads);
    if (with_q)
      maps.Q =
          RestrictMap(T.coarse(l).finer_vertex, S.mesh(l + 1), S.mesh(l), maps.Q, config.threads);
  }
  for (int l = k; l < h.top(); ++l) {
    maps.full.P = ProlongMap(S.coarse(l), T.mesh(l), T.mesh(l + 1), maps.full.P, config.threads);
    if (with_q)
      maps.full.Q = ProlongMap(T.coarse(l), S.mesh(l), S.mesh(l + 1), maps.full.Q, config.threads);
  }
  return maps;
}

// The coarse-to-fine run (config.multiscale): simplify both meshes keeping the landmark vertices,
// restrict the initial maps to the coarsest level, then at each level iterate with LevelConfig and
// prolong Y, Ỹ, P, Q to the next, with soft landmark anchors per LevelConfig.
// Checkpoints hold the state of the level being iterated and its number; --resume rebuilds the
// (deterministic) levels and continues inside that level. On --resume *log holds the earlier log.
MultiscaleOutcome RunLevels(const MatchConfig& config, const Hierarchies& h,
                            const LevelInitialMaps& initial, double seconds_levels,
                            const RunOptions& options, const CheckpointFiles& files, RunLog* log,
                            std::vector<LevelSummary>* levels) {
  const bool bijective = config.model == MatchModel::kBijective;
  const int threads = config.threads;
  auto t = Clock::now();
  const MeshHierarchy &sources = h.sources, &targets = h.targets;
  MatchState state;
  state.P = initial.P;
  state.Q = initial.Q;

  MultiscaleOutcome outcome;
  auto summary_of = [&](int l) {
    LevelSummary level;
    level.level = l;
    level.source_vertices = sources.mesh(l).num_vertices();
    level.target_vertices = targets.mesh(l).num_vertices();
    return level;
  };
  int start_level = 0;
  MatchState resumed;
  if (options.resume) {
    start_level = CheckpointLevel(files.checkpoint, files.fingerprint);
    if (start_level >= sources.num_levels())
      throw InputError(files.checkpoint + ": bad checkpoint: level " + std::to_string(start_level) +
                       " of a run with " + std::to_string(sources.num_levels()) + " levels");
    const TriangleMesh &s = sources.mesh(start_level), &tm = targets.mesh(start_level);
    resumed = LoadCheckpoint(files.checkpoint, files.fingerprint, s.num_vertices(), s.num_faces(),
                             bijective ? tm.num_vertices() : 0, tm.num_faces());
    // The log of the earlier levels, then the resumed level's first iterations.
    const size_t earlier = std::count_if(log->levels.begin(), log->levels.end(),
                                         [&](int l) { return l < start_level; });
    log->Truncate(earlier + resumed.iteration);
    outcome.resumed_from_iteration = static_cast<int>(log->records.size());
    for (int l = 0; l < start_level; ++l) {  // the finished levels, as far as the log tells
      LevelSummary level = summary_of(l);
      level.stop_reason = "finished before --resume";
      for (size_t k = 0; k < log->records.size(); ++k)
        if (log->levels[k] == l) {
          const IterationRecord& r = log->records[k];
          ++level.iterations;
          level.seconds += r.seconds_p + r.seconds_y + r.seconds_q + r.seconds_ytilde;
          level.final_total = r.total;
        }
      levels->push_back(level);
    }
    if (options.progress)
      std::fprintf(options.progress, "resuming from %s at level %d, iteration %d\n",
                   files.checkpoint.c_str(), start_level, resumed.iteration);
  }
  int run_here = 0;
  for (int l = start_level; l < sources.num_levels(); ++l) {
    LevelSummary level = summary_of(l);
    MatcherOptions level_options = ToMatcherOptions(LevelConfig(config, l));
    Matcher matcher(sources.mesh(l), targets.mesh(l), level_options);
    if (level_options.landmark_weight > 0.0) matcher.SetLandmarkAnchors(h.LandmarksAt(l).pairs);
    if (l == 0) matcher.Initialize(state.P, state.Q);
    if (l == start_level && options.resume)
      matcher.Restore(resumed);
    else if (l > 0)
      matcher.Restore(state);
    level.seconds_setup =
        std::chrono::duration<double>(Clock::now() - t).count() + (l == 0 ? seconds_levels : 0.0);
    if (options.progress)
      std::fprintf(options.progress, "level %d: %d × %d vertices, at most %d iterations\n", l,
                   level.source_vertices, level.target_vertices, level_options.max_iterations);
    t = Clock::now();
    const int run_before = run_here;
    auto save = [&] {
      SaveCheckpoint(files.checkpoint, matcher.state(), files.fingerprint, l);
      WriteLogs(files.dir, *log);
    };
    const int offset = static_cast<int>(log->records.size()) - matcher.state().iteration;
    IterateLevel(matcher, l, offset, level_options.max_iterations, options, &run_here, log,
                 [&](const IterationRecord& rec, bool stopping) {
                   if (config.checkpoint_interval > 0 &&
                       (rec.iteration % config.checkpoint_interval == 0 || stopping))
                     save();
                 });
    level.seconds = std::chrono::duration<double>(Clock::now() - t).count();
    level.iterations = matcher.state().iteration;
    level.final_total = log->records.empty() ? 0.0 : log->records.back().total;
    outcome.finished = matcher.Done();
    level.stop_reason = outcome.finished ? matcher.StopReason() : "stopped on request";
    outcome.stop_reason = level.stop_reason;
    levels->push_back(level);
    if (!outcome.finished) {
      // Stopped before this level's first iteration here: its starting state is the checkpoint.
      if (config.checkpoint_interval > 0 && run_here == run_before) save();
      return outcome;
    }

    t = Clock::now();
    if (l + 1 == sources.num_levels()) {
      if (config.final_projection) outcome.final_projection = matcher.ProjectFinal();
      outcome.state = matcher.state();
      break;
    }
    // Prolong to level l + 1 (fresh trust regions and stopping counters: a new problem size).
    const MatchState& done = matcher.state();
    const MeshLevel& s_level = sources.coarse(l);
    const MeshLevel& t_level = targets.coarse(l);
    state = MatchState();
    state.Y = ProlongPositions(s_level, done.Y);
    state.P = ProlongMap(s_level, targets.mesh(l), targets.mesh(l + 1), done.P, threads);
    if (bijective) {
      state.Ytilde = ProlongPositions(t_level, done.Ytilde);
      state.Q = ProlongMap(t_level, sources.mesh(l), sources.mesh(l + 1), done.Q, threads);
    }
  }
  return outcome;
}

}  // namespace

MatcherOptions ToMatcherOptions(const MatchConfig& config) {
  MatcherOptions options;
  options.model = config.model;
  options.unit_area = config.unit_area;
  options.elastic = config.elastic;
  options.beta = config.beta;
  options.gamma = config.gamma;
  options.eta = config.eta;
  options.max_iterations = config.max_iterations;
  options.relative_tolerance = config.relative_tolerance;
  options.patience = config.patience;
  options.max_failed_steps = config.max_failed_steps;
  options.solver = config.solver;
  options.solver_final_stage = config.solver_final_stage;
  options.threads = config.threads;
  options.diagnostics_interval = config.diagnostics_interval;
  options.landmark_weight = config.landmark_weight;
  options.curvature_feature_weight = config.curvature_feature_weight;
  options.curvature_feature_estimator = config.curvature_feature_estimator;
  options.curvature_feature_quantile = config.curvature_feature_quantile;
  options.curvature_feature_smoothing = config.curvature_feature_smoothing;
  options.curvature_feature_late_from = config.curvature_feature_late_from;
  options.curvature_feature_late_smoothing = config.curvature_feature_late_smoothing;
  options.curvature_feature_fade = config.curvature_feature_fade;
  options.curvature_alignment_weight = config.curvature_alignment_weight;
  options.curvature_alignment_radius = config.curvature_alignment_radius;
  options.final_projection_curvature_scale = config.final_projection_curvature_scale;
  options.reorder_meshes = config.reorder_meshes;
  options.fold_guard = config.fold_guard;
  options.projection_guard = config.projection_guard;
  options.projection_guard_halvings = config.projection_guard_halvings;
  return options;
}

const std::vector<const char*>& OutputFiles::All() {
  static const std::vector<const char*> names = {kMap,
                                                 kMapReverse,
                                                 kInitialMap,
                                                 kInitialMapReverse,
                                                 kDeformedSource,
                                                 kDeformedTarget,
                                                 kRemeshedTarget,
                                                 kConfig,
                                                 kLogCsv,
                                                 kLogJson,
                                                 kSummary,
                                                 kCheckpoint,
                                                 kPanel,
                                                 kTexturedTarget,
                                                 "target_textured.mtl",
                                                 "target_textured_texture.png",
                                                 kTexturedSource,
                                                 "source_textured.mtl",
                                                 "source_textured_texture.png",
                                                 kNormalsSource};
  return names;
}

bool OutputFiles::IsOutputName(const std::string& name) {
  for (const char* n : All())
    if (name == n) return true;
  return false;
}

RunSummary RunMatch(const MatchConfig& config, const RunOptions& options) {
  const auto start = Clock::now();
  RunSummary summary;
  summary.output_directory = config.output_directory;
  const std::string& dir = config.output_directory;
  const bool multiscale = !config.multiscale.levels.empty();

  // Inputs in input units, then working units.
  const LoadedMesh source_in = LoadMesh(config.source);
  const LoadedMesh target_in = LoadMesh(config.target);
  const bool bijective = config.model == MatchModel::kBijective;
  const Similarity to_unit_source =
      config.unit_area ? UnitAreaSimilarity(source_in.mesh) : Similarity();
  const Similarity to_unit_target =
      config.unit_area ? UnitAreaSimilarity(target_in.mesh) : Similarity();
  const TriangleMesh source = source_in.mesh.WithVertices(to_unit_source.Apply(source_in.mesh.V()));
  const TriangleMesh target = target_in.mesh.WithVertices(to_unit_target.Apply(target_in.mesh.V()));
  if (options.progress)
    for (const auto& [name, mesh] :
         {std::pair{"source", &source_in}, std::pair{"target", &target_in}})
      for (const std::string& w : mesh->warnings)
        std::fprintf(options.progress, "warning: %s mesh: %s\n", name, w.c_str());

  // Every input is read and checked before anything in the output directory is touched: a
  // refused run leaves an earlier result there as it was.
  CheckOutputsSpareInputs(config);
  const std::string resolved = ConfigToYaml(config);
  const uint64_t fingerprint = Fingerprint(resolved);
  // Multiscale: the levels first, so that the initializer can run on one of them.
  const auto levels_start = Clock::now();
  const std::unique_ptr<const Hierarchies> hierarchies =
      multiscale ? std::make_unique<const Hierarchies>(config, source, target) : nullptr;
  const double seconds_levels = std::chrono::duration<double>(Clock::now() - levels_start).count();
  LevelInitialMaps level_maps;
  if (multiscale) level_maps = BuildLevelInitialMaps(config, *hierarchies);
  const InitialMapPair initial =
      multiscale ? level_maps.full : BuildInitialMaps(config, source, target);
  const std::optional<GroundTruth> gt = LoadGroundTruth(config.ground_truth, source, target);
  Matcher matcher(source, target, ToMatcherOptions(config));
  if (options.progress &&
      (config.curvature_feature_weight > 0 || config.curvature_alignment_weight > 0))
    std::fprintf(options.progress, "curvature feature: H of both meshes in %.3f s\n",
                 matcher.curvature_feature_seconds());
  if (options.inject_step_failure) {
    matcher.SetStepObserver([&matcher, fail = options.inject_step_failure](StepReport* report) {
      if (!fail(matcher.state().iteration + 1)) return;
      report->success = false;
      report->message = "injected failure";
    });
  }
  matcher.Initialize(initial.P, initial.Q);
  if (config.landmark_weight > 0.0)
    matcher.SetLandmarkAnchors(ConfiguredLandmarks(config.initial_map, source, target).pairs);
  summary.initial = matcher.EvaluateCurrent();
  const std::string checkpoint = Join(dir, OutputFiles::kCheckpoint);
  if (options.resume) {
    if (!fs::exists(checkpoint))
      throw InputError("--resume: there is no checkpoint " + checkpoint +
                       " (run without --resume to start)");
    if (!multiscale)  // a multiscale checkpoint lives on a level's meshes (RunLevels loads it)
      matcher.Restore(LoadCheckpoint(checkpoint, fingerprint, source.num_vertices(),
                                     source.num_faces(), bijective ? target.num_vertices() : 0,
                                     target.num_faces()));
  }

  RunLog log;
  std::vector<LevelSummary> levels;
  fs::create_directories(dir);
  if (options.resume) {
    log = ReadLogCsv(Join(dir, OutputFiles::kLogCsv));
    if (!multiscale) {
      log.Truncate(matcher.state().iteration);
      if (options.progress)
        std::fprintf(options.progress, "resuming from %s at iteration %d\n", checkpoint.c_str(),
                     matcher.state().iteration);
    }
  } else {
    RemoveEarlierResults(dir);  // the directory then holds this run only, even if it fails
    if (options.progress)
      std::fprintf(
          options.progress,
          "%s → %s (%s model, %d × %d vertices, %zu coarser levels); initial map: %s; E0 = %.6e\n",
          config.source.c_str(), config.target.c_str(), bijective ? "bijective" : "injective",
          source.num_vertices(), target.num_vertices(), config.multiscale.levels.size(),
          initial.description.c_str(), summary.initial.total);
  }
  WriteFileAtomically(Join(dir, OutputFiles::kConfig), [&](std::ostream& out) { out << resolved; });
  WriteSurfaceMap(Join(dir, OutputFiles::kInitialMap), initial.P, target.num_vertices(),
                  target.num_faces());
  if (bijective)
    WriteSurfaceMap(Join(dir, OutputFiles::kInitialMapReverse), initial.Q, source.num_vertices(),
                    source.num_faces());

  int first_iteration = matcher.state().iteration;
  int run_here = 0;
  MatchState result;
  std::optional<Matcher::FinalProjectionReport> final_projection;
  if (multiscale) {
    const MultiscaleOutcome outcome =
        RunLevels(config, *hierarchies, level_maps, seconds_levels, options,
                  {dir, checkpoint, fingerprint}, &log, &levels);
    first_iteration = outcome.resumed_from_iteration;
    result = outcome.state;
    summary.finished = outcome.finished;
    summary.stop_reason = outcome.stop_reason;
    summary.iterations = static_cast<int>(log.records.size());
    final_projection = outcome.final_projection;
  } else {
    IterateLevel(matcher, 0, 0, config.max_iterations, options, &run_here, &log,
                 [&](const IterationRecord& rec, bool stopping) {
                   if (config.checkpoint_interval > 0 &&
                       (rec.iteration % config.checkpoint_interval == 0 || stopping)) {
                     SaveCheckpoint(checkpoint, matcher.state(), fingerprint);
                     WriteLogs(dir, log);
                   }
                 });
    summary.iterations = matcher.state().iteration;
    summary.finished = matcher.Done();
    summary.stop_reason = summary.finished ? matcher.StopReason() : "stopped on request";
    if (!summary.finished && config.checkpoint_interval > 0 && run_here == 0 && !options.resume)
      SaveCheckpoint(checkpoint, matcher.state(),
                     fingerprint);  // stopped before the first iteration
    if (summary.finished && config.final_projection) final_projection = matcher.ProjectFinal();
    result = matcher.state();
  }
  summary.final = log.records.empty() ? summary.initial : log.records.back();
  WriteLogs(dir, log);
  if (!summary.finished) return summary;
  if (final_projection && options.progress)
    std::fprintf(options.progress,
                 "final projection: %d P rows and %d Q rows changed faces, the projection guard "
                 "reset %d and %d\n",
                 final_projection->p_changed, final_projection->q_changed,
                 final_projection->p_held_back, final_projection->q_held_back);

  // Optional local unfolding of the finished maps (iterations.fold_repair_rounds).
  FoldRepairStats repair, repair_reverse;
  if (config.fold_repair_rounds > 0) {
    const FoldRepairOptions repair_options{config.fold_repair_rounds, FoldRepairOptions().sweeps,
                                           config.threads};
    result.P = RepairFolds(source, target, result.P, repair_options, &repair);
    if (bijective)
      result.Q = RepairFolds(target, source, result.Q, repair_options, &repair_reverse);
    if (options.progress)
      std::fprintf(options.progress,
                   "fold repair: P flipped %d -> %d, degenerate %d -> %d (%d rows moved)\n",
                   repair.flipped_before, repair.flipped_after, repair.degenerate_before,
                   repair.degenerate_after, repair.rows_changed);
  }

  // Results, in the input units of the mesh each lives on.
  const MatchState& s = result;
  WriteSurfaceMap(Join(dir, OutputFiles::kMap), s.P, target.num_vertices(), target.num_faces());
  WriteMesh(Join(dir, OutputFiles::kDeformedSource), to_unit_target.Inverse(s.Y), source.F());
  WriteMesh(Join(dir, OutputFiles::kRemeshedTarget), s.P.Apply(target_in.mesh.V(), target.F()),
            source.F());
  if (bijective) {
    WriteSurfaceMap(Join(dir, OutputFiles::kMapReverse), s.Q, source.num_vertices(),
                    source.num_faces());
    WriteMesh(Join(dir, OutputFiles::kDeformedTarget), to_unit_source.Inverse(s.Ytilde),
              target.F());
  }
  const double seconds_matching = std::chrono::duration<double>(Clock::now() - start).count();

  // Error measures of the initial and the final map (paper §6.1), when ground truth is named.
  EvaluationOptions eval_options;
  eval_options.geodesic.threads = config.threads;  // 0 = all cores, as everywhere
  eval_options.partial = !config.unit_area;
  // Both in one pass: each ground-truth point's geodesic solve serves the two maps.
  const std::vector<MapEvaluation> evals = EvaluateMaps(
      source, target,
      {{&initial.P, bijective ? &initial.Q : nullptr}, {&s.P, bijective ? &s.Q : nullptr}},
      gt ? &*gt : nullptr, eval_options);
  const MapEvaluation& initial_eval = evals[0];
  const MapEvaluation& final_eval = evals[1];
  WriteEvaluations({{"initial", initial_eval}, {"result", final_eval}}, Join(dir, "evaluation"));
  if (options.progress)
    std::fprintf(options.progress, "result: %s\n", FormatEvaluation(final_eval).c_str());

  // Pictures: the panel target | initial | result, the texture and the normals carried through P.
  if (config.write_panel) {
    // Captions name each pane and, with ground truth, its mean geodesic error.
    auto caption = [](const char* name, const MapEvaluation& e) {
      if (!e.geodesic) return std::string(name);
      char text[96];
      std::snprintf(text, sizeof text, "%s - mean error %.4f", name, e.geodesic->stats.mean);
      return std::string(text);
    };
    PanelOptions panel;
    panel.captions = {"target", caption("initial map", initial_eval),
                      caption("result", final_eval)};
    WritePanel(Join(dir, OutputFiles::kPanel), source_in.mesh, target_in.mesh, &initial.P, s.P,
               panel);
    const Eigen::MatrixX2d target_uv = PlanarProjectionUV(target_in.mesh.V());
    const Image texture = MakeCheckerTexture(1024, DefaultCheckerCells(target.num_vertices()));
    WriteTexturedObj(Join(dir, OutputFiles::kTexturedTarget), target_in.mesh.V(), target.F(),
                     target_uv, texture);
    WriteTexturedObj(Join(dir, OutputFiles::kTexturedSource), source_in.mesh.V(), source.F(),
                     TransferUV(s.P, target_uv, target.F()), texture);
    WriteColoredPly(Join(dir, OutputFiles::kNormalsSource), source_in.mesh.V(), source.F(),
                    TransferNormalColors(s.P, target_in.mesh));
  }
  summary.seconds = std::chrono::duration<double>(Clock::now() - start).count();

  Totals totals;
  for (const IterationRecord& r : log.records) {
    totals.p += r.seconds_p;
    totals.y += r.seconds_y;
    totals.q += r.seconds_q;
    totals.ytilde += r.seconds_ytilde;
  }
  JsonWriter j;
  j.BeginObject();
  j.Field("source", config.source).Field("target", config.target);
  j.Field("model", bijective ? "bijective" : "injective");
  j.Field("source_vertices", source.num_vertices()).Field("target_vertices", target.num_vertices());
  j.Field("initial_map", initial.description);
  j.Field("iterations", summary.iterations).Field("stop_reason", summary.stop_reason);
  // After --resume the wall times cover this invocation only; seconds_by_step covers every
  // iteration (it is summed from the whole log).
  j.Field("resumed_from_iteration", first_iteration);
  j.Field("seconds_total", summary.seconds).Field("seconds_matching", seconds_matching);
  j.Key("seconds_by_step").BeginObject();
  j.Field("p", totals.p).Field("y", totals.y).Field("q", totals.q).Field("ytilde", totals.ytilde);
  j.EndObject();
  if (final_projection) {  // the read-out against the last iteration's P-, Q-steps
    j.Key("final_projection").BeginObject();
    j.Field("p_changed", final_projection->p_changed)
        .Field("q_changed", final_projection->q_changed);
    j.Field("p_held_back", final_projection->p_held_back)
        .Field("q_held_back", final_projection->q_held_back);
    j.EndObject();
  }
  if (config.fold_repair_rounds > 0) {
    j.Key("fold_repair").BeginObject();
    for (const auto& [key, r] :
         {std::pair{"forward", &repair}, std::pair{"backward", &repair_reverse}}) {
      if (key == std::string("backward") && !bijective) continue;
      j.Key(key).BeginObject();
      j.Field("flipped_before", r->flipped_before).Field("flipped_after", r->flipped_after);
      j.Field("degenerate_before", r->degenerate_before)
          .Field("degenerate_after", r->degenerate_after);
      j.Field("rounds_accepted", r->rounds_accepted).Field("rows_changed", r->rows_changed);
      j.EndObject();
    }
    j.EndObject();
  }
  if (!levels.empty()) {
    j.Key("levels").BeginArray();
    for (const LevelSummary& l : levels) {
      j.BeginObject();
      j.Field("level", l.level)
          .Field("source_vertices", l.source_vertices)
          .Field("target_vertices", l.target_vertices);
      j.Field("iterations", l.iterations).Field("stop_reason", l.stop_reason);
      j.Field("seconds_setup", l.seconds_setup)
          .Field("seconds", l.seconds)
          .Field("final_total", l.final_total);
      j.EndObject();
    }
    j.EndArray();
  }
  j.Key("initial_energy");
  AddRecord(j, summary.initial);
  j.Key("final_energy");
  AddRecord(j, summary.final);
  j.Field("evaluation_directory", Join(dir, "evaluation"));
  j.Key("evaluation").BeginObject();
  j.Key("initial").Raw(EvaluationSummaryJson(initial_eval));
  j.Key("result").Raw(EvaluationSummaryJson(final_eval));
  j.EndObject();
  j.EndObject();
  WriteFileAtomically(Join(dir, OutputFiles::kSummary), [&](std::ostream& out) { out << j.str(); });
  return summary;
}

}  // namespace libmatch
