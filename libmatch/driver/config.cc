#include "libmatch/driver/config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "libmatch/util/error.h"

namespace libmatch {
namespace {

namespace fs = std::filesystem;

// Reads typed fields from one YAML map and remembers which keys were read, so that anything left
// over can be reported as unknown.
class FieldReader {
 public:
  FieldReader(const YAML::Node& node, std::string prefix, const std::string& file,
              std::set<std::string>* used)
      : node_(node), prefix_(std::move(prefix)), file_(file), used_(used) {
    if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
      Fail(node_, prefix_.empty() ? "the document" : "'" + prefix_ + "'", "must be a mapping");
  }

  template <typename T>
  void Get(const std::string& key, T* value) const {
    const YAML::Node n = Child(key);
    if (!n.IsDefined()) return;
    if (!n.IsScalar()) Fail(n, Name(key), "must be a single value");
    try {
      *value = n.as<T>();
    } catch (const YAML::Exception&) {
      Fail(n, Name(key), std::string("expected ") + TypeName<T>() + ", got '" + n.Scalar() + "'");
    }
  }

  void GetList(const std::string& key, std::vector<int>* value) const {
    const YAML::Node n = Child(key);
    if (!n.IsDefined()) return;
    if (!n.IsSequence()) Fail(n, Name(key), "must be a list of integers");
    value->clear();
    for (const YAML::Node& item : n) {
      try {
        value->push_back(item.as<int>());
      } catch (const YAML::Exception&) {
        Fail(item, Name(key), "expected integers, got '" + item.Scalar() + "'");
      }
    }
  }

  void GetChoice(const std::string& key, std::string* value, const std::vector<std::string>& choices) const {
    Get(key, value);
    const YAML::Node n = Child(key);
    if (!n.IsDefined()) return;
    for (const std::string& c : choices)
      if (*value == c) return;
    std::string list;
    for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
    Fail(n, Name(key), "must be one of " + list + ", got '" + *value + "'");
  }

  void GetPositive(const std::string& key, double* value, bool allow_zero = true) const {
    Get(key, value);
    const YAML::Node n = Child(key);
    if (n.IsDefined() && (!std::isfinite(*value) || *value < 0 || (!allow_zero && *value == 0)))
      Fail(n, Name(key), allow_zero ? "must be a finite number ≥ 0" : "must be a finite number > 0");
  }

  FieldReader Sub(const std::string& key) const {
    return FieldReader(Child(key), Name(key), file_, used_);
  }
  bool Has(const std::string& key) const { return Child(key).IsDefined(); }
  [[noreturn]] void Fail(const YAML::Node& n, const std::string& what, const std::string& why) const {
    throw InputError(file_ + ":" + std::to_string(n.Mark().line + 1) + ": " + what + " " + why);
  }
  std::string Name(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

 private:
  YAML::Node Child(const std::string& key) const {
    if (!node_.IsDefined() || node_.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
    used_->insert(Name(key));
    return node_[key];
  }
  template <typename T>
  static const char* TypeName() {
    if (std::is_same<T, bool>::value) return "true or false";
    if (std::is_integral<T>::value) return "an integer";
    if (std::is_floating_point<T>::value) return "a number";
    return "a string";
  }

  YAML::Node node_;
  std::string prefix_;
  const std::string& file_;
  std::set<std::string>* used_;
};

void ReportUnknownKeys(const YAML::Node& node, const std::string& prefix, const std::set<std::string>& used,
                       const std::string& file) {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (!used.count(name))
      throw InputError(file + ":" + std::to_string(kv.first.Mark().line + 1) + ": unknown key '" + name +
                       "' (see `match --help` for the fields)");
    ReportUnknownKeys(kv.second, name, used, file);
  }
}

// Sets key.path=value in `root`, creating maps on the way.
void ApplyOverride(YAML::Node root, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + assignment + ": cannot parse value: " + e.what());
  }
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) keys.push_back(k);
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next = chain.back()[keys[i]];
    if (next && !next.IsMap())
      throw InputError("--set " + assignment + ": '" + keys[i] + "' is not a section");
    if (!next) chain.back()[keys[i]] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(chain.back()[keys[i]]);
  }
  chain.back()[keys.back()] = value;
}

Schedule ReadSchedule(const FieldReader& parent, const std::string& key, Schedule fallback) {
  if (!parent.Has(key)) return fallback;
  const FieldReader r = parent.Sub(key);
  std::string kind = fallback.kind == Schedule::Kind::kConstant
                         ? "constant"
                         : fallback.kind == Schedule::Kind::kLinear ? "linear" : "geometric";
  double value = fallback.start;
  r.GetChoice("kind", &kind, {"constant", "linear", "geometric"});
  Schedule s = fallback;
  if (kind == "constant") {
    r.GetPositive("value", &value);
    s = Schedule::Constant(value);
  } else {
    s.kind = kind == "linear" ? Schedule::Kind::kLinear : Schedule::Kind::kGeometric;
    r.GetPositive("start", &s.start);
    r.GetPositive("end", &s.end);
    r.Get("iterations", &s.ramp_iterations);
    if (s.ramp_iterations < 1) throw InputError(parent.Name(key) + ".iterations must be ≥ 1");
    if (s.kind == Schedule::Kind::kGeometric && !(s.start > 0 && s.end > 0))
      throw InputError(parent.Name(key) + ": a geometric schedule needs start, end > 0");
  }
  return s;
}

std::string Resolve(const fs::path& base, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (base / p).lexically_normal().string();
}

const char* ScheduleKind(const Schedule& s) {
  return s.kind == Schedule::Kind::kConstant ? "constant"
                                              : s.kind == Schedule::Kind::kLinear ? "linear" : "geometric";
}

// The config in `root`, read from `path` (named in messages); relative paths resolve against `base`.
MatchConfig ReadMatchConfig(YAML::Node root, const std::string& path, const fs::path& base,
                            const std::vector<std::string>& overrides) {
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const std::string& o : overrides) ApplyOverride(root, o);

  MatchConfig c;
  c.config_path = path;
  std::set<std::string> used;
  const FieldReader r(root, "", path, &used);
  r.Get("source", &c.source);
  r.Get("target", &c.target);
  std::string model = "bijective";
  r.GetChoice("model", &model, {"injective", "bijective"});
  c.model = model == "injective" ? MatchModel::kInjective : MatchModel::kBijective;
  r.Get("unit_area", &c.unit_area);

  const FieldReader init = r.Sub("initial_map");
  init.GetChoice("method", &c.initial_map.method, {"nearest", "map_file", "vertex_map", "spectral", "orbifold"});
  init.Get("file", &c.initial_map.file);
  init.Get("reverse_file", &c.initial_map.reverse_file);
  init.Get("one_based", &c.initial_map.one_based);
  init.GetChoice("align", &c.initial_map.align, {"none", "icp", "landmarks", "landmarks+icp"});
  init.Get("allow_reflection", &c.initial_map.allow_reflection);
  init.GetChoice("orbifold", &c.initial_map.orbifold, {"442", "2222"});
  init.Get("landmarks", &c.initial_map.landmarks);
  init.Get("source_landmarks", &c.initial_map.source_landmarks);
  init.Get("target_landmarks", &c.initial_map.target_landmarks);
  init.GetList("landmark_lines", &c.initial_map.landmark_lines);
  const FieldReader spectral = init.Sub("spectral");
  SpectralInitOptions& so = c.initial_map.spectral;
  spectral.Get("fmap_size", &so.num_eigs_fmap);
  spectral.Get("zoomout", &so.zoomout);
  spectral.Get("zoomout_start", &so.zoomout_start);
  spectral.Get("zoomout_end", &so.zoomout_end);
  spectral.Get("zoomout_step", &so.zoomout_step);
  spectral.GetChoice("landmark_guidance", &c.initial_map.landmark_guidance,
                     {"none", "moderate", "strong", "select"});
  if (so.num_eigs_fmap < 2 || so.zoomout_start < 1 || so.zoomout_start > so.num_eigs_fmap ||
      so.zoomout_end < so.zoomout_start || so.zoomout_step < 1)
    throw InputError(path + ": initial_map.spectral needs fmap_size >= 2, 1 <= zoomout_start <= "
                     "fmap_size, zoomout_end >= zoomout_start and zoomout_step >= 1");

  const FieldReader energy = r.Sub("energy");
  energy.GetPositive("alpha", &c.elastic.alpha);
  energy.GetPositive("eta", &c.elastic.eta);
  energy.GetPositive("mu", &c.elastic.mu);
  energy.GetPositive("lambda", &c.elastic.lambda);
  energy.GetPositive("epsilon", &c.elastic.epsilon, false);
  std::string bending = "cosine";
  energy.GetChoice("bending", &bending, {"cosine", "discrete_shells"});
  c.elastic.bending = bending == "cosine" ? BendingModel::kCosine : BendingModel::kDiscreteShells;

  const FieldReader schedule = r.Sub("schedule");
  c.beta = ReadSchedule(schedule, "beta", c.beta);
  c.gamma = ReadSchedule(schedule, "gamma", c.gamma);
  c.eta_scheduled = schedule.Has("eta");
  c.eta = ReadSchedule(schedule, "eta", Schedule::Constant(c.elastic.eta));

  const FieldReader iterations = r.Sub("iterations");
  iterations.Get("max", &c.max_iterations);
  iterations.GetPositive("relative_tolerance", &c.relative_tolerance);
  iterations.Get("patience", &c.patience);
  iterations.Get("max_failed_steps", &c.max_failed_steps);
  if (c.max_iterations < 0 || c.patience < 1 || c.max_failed_steps < 1)
    throw InputError(path + ": iterations.max must be ≥ 0, patience and max_failed_steps ≥ 1");

  const FieldReader solver = r.Sub("solver");
  std::string solver_path = "lm";
  solver.GetChoice("path", &solver_path, {"lm", "lbfgs"});
  c.solver.path = solver_path == "lm" ? SolverPath::kLevenbergMarquardt : SolverPath::kLbfgs;
  solver.Get("lbfgs_max_iterations", &c.solver.max_iterations);
  solver.Get("lm_max_iterations", &c.solver.lm_max_iterations);
  std::string linear = c.solver.linear_solver == StepSolverOptions::LinearSolver::kSparseCholesky ? "cholesky" : "cg";
  solver.GetChoice("linear_solver", &linear, {"cholesky", "cg"});
  c.solver.linear_solver = linear == "cholesky" ? StepSolverOptions::LinearSolver::kSparseCholesky
                                                : StepSolverOptions::LinearSolver::kConjugateGradients;
  solver.Get("max_linear_iterations", &c.solver.max_linear_iterations);
  solver.GetPositive("initial_trust_region_radius", &c.solver.initial_trust_region_radius, false);
  solver.GetPositive("gradient_tolerance", &c.solver.gradient_tolerance);
  solver.GetPositive("function_tolerance", &c.solver.function_tolerance);
  if (c.solver.max_iterations < 1 || c.solver.lm_max_iterations < 1 || c.solver.max_linear_iterations < 1)
    throw InputError(path + ": solver iteration limits must be ≥ 1");

  r.Get("threads", &c.threads);
  if (c.threads < 0) throw InputError(path + ": threads must be ≥ 0 (0 = all cores)");
  c.solver.threads = c.threads;

  const FieldReader output = r.Sub("output");
  output.Get("directory", &c.output_directory);
  output.Get("checkpoint_interval", &c.checkpoint_interval);
  output.Get("panel", &c.write_panel);
  output.Get("progress", &c.progress);

  const FieldReader multiscale = r.Sub("multiscale");
  multiscale.GetList("levels", &c.multiscale.levels);
  multiscale.GetList("iterations", &c.multiscale.iterations);
  for (size_t l = 0; l < c.multiscale.levels.size(); ++l)
    if (c.multiscale.levels[l] < 4 || (l > 0 && c.multiscale.levels[l] <= c.multiscale.levels[l - 1]))
      throw InputError(path + ": multiscale.levels must be increasing vertex counts, each ≥ 4");
  if (!c.multiscale.iterations.empty() && c.multiscale.iterations.size() != c.multiscale.levels.size() + 1)
    throw InputError(path + ": multiscale.iterations needs one entry per level, the full meshes last (" +
                     std::to_string(c.multiscale.levels.size() + 1) + " entries)");
  for (int n : c.multiscale.iterations)
    if (n < 1) throw InputError(path + ": multiscale.iterations must be ≥ 1");

  const FieldReader gt = r.Sub("ground_truth");
  gt.GetChoice("type", &c.ground_truth.type, {"none", "vts", "landmarks", "v2v", "map"});
  gt.Get("source", &c.ground_truth.source);
  gt.Get("target", &c.ground_truth.target);
  gt.Get("target_symmetric", &c.ground_truth.target_symmetric);
  gt.Get("find_symmetric", &c.ground_truth.find_symmetric);
  gt.Get("skip_landmarks", &c.ground_truth.skip_landmarks);

  ReportUnknownKeys(root, "", used, path);
  try {
    c.elastic.Check();
  } catch (const InputError& e) {
    throw InputError(path + ": energy: " + e.what());
  }

  // Paths in the file are relative to the file's directory.
  for (std::string* p : {&c.source, &c.target, &c.initial_map.file, &c.initial_map.reverse_file,
                         &c.initial_map.landmarks, &c.initial_map.source_landmarks,
                         &c.initial_map.target_landmarks, &c.ground_truth.source, &c.ground_truth.target,
                         &c.ground_truth.target_symmetric})
    *p = Resolve(base, *p);
  if (c.source.empty()) throw InputError(path + ": 'source' (the source mesh) is required");
  if (c.target.empty()) throw InputError(path + ": 'target' (the target mesh) is required");
  if (c.output_directory.empty()) c.output_directory = "out/" + fs::path(path).stem().string();
  if ((c.initial_map.method == "map_file" || c.initial_map.method == "vertex_map") && c.initial_map.file.empty())
    throw InputError(path + ": initial_map.method '" + c.initial_map.method + "' needs initial_map.file");
  return c;
}

}  // namespace

MatchConfig LoadMatchConfig(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open config file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  return ReadMatchConfig(root, path, fs::path(path).parent_path(), overrides);
}

MatchConfig LoadMatchConfigFromText(const std::string& yaml, const std::string& name,
                                    const std::string& base_directory, const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  return ReadMatchConfig(root, name, base_directory, overrides);
}

std::string ConfigToYaml(const MatchConfig& c) {
  YAML::Emitter out;
  auto schedule = [&](const char* key, const Schedule& s) {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "kind" << YAML::Value
        << ScheduleKind(s);
    if (s.kind == Schedule::Kind::kConstant) {
      out << YAML::Key << "value" << YAML::Value << s.start;
    } else {
      out << YAML::Key << "start" << YAML::Value << s.start << YAML::Key << "end" << YAML::Value << s.end
          << YAML::Key << "iterations" << YAML::Value << s.ramp_iterations;
    }
    out << YAML::EndMap;
  };
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "source" << YAML::Value << c.source;
  out << YAML::Key << "target" << YAML::Value << c.target;
  out << YAML::Key << "model" << YAML::Value << (c.model == MatchModel::kInjective ? "injective" : "bijective");
  out << YAML::Key << "unit_area" << YAML::Value << c.unit_area;
  out << YAML::Key << "initial_map" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "method" << YAML::Value << c.initial_map.method;
  out << YAML::Key << "file" << YAML::Value << c.initial_map.file;
  out << YAML::Key << "reverse_file" << YAML::Value << c.initial_map.reverse_file;
  out << YAML::Key << "one_based" << YAML::Value << c.initial_map.one_based;
  out << YAML::Key << "align" << YAML::Value << c.initial_map.align;
  out << YAML::Key << "allow_reflection" << YAML::Value << c.initial_map.allow_reflection;
  out << YAML::Key << "orbifold" << YAML::Value << YAML::DoubleQuoted << c.initial_map.orbifold;
  out << YAML::Key << "landmarks" << YAML::Value << c.initial_map.landmarks;
  out << YAML::Key << "source_landmarks" << YAML::Value << c.initial_map.source_landmarks;
  out << YAML::Key << "target_landmarks" << YAML::Value << c.initial_map.target_landmarks;
  out << YAML::Key << "landmark_lines" << YAML::Value << YAML::Flow << c.initial_map.landmark_lines;
  const SpectralInitOptions& so = c.initial_map.spectral;
  out << YAML::Key << "spectral" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "fmap_size" << YAML::Value << so.num_eigs_fmap;
  out << YAML::Key << "zoomout" << YAML::Value << so.zoomout;
  out << YAML::Key << "zoomout_start" << YAML::Value << so.zoomout_start;
  out << YAML::Key << "zoomout_end" << YAML::Value << so.zoomout_end;
  out << YAML::Key << "zoomout_step" << YAML::Value << so.zoomout_step;
  out << YAML::Key << "landmark_guidance" << YAML::Value << c.initial_map.landmark_guidance;
  out << YAML::EndMap;
  out << YAML::EndMap;
  out << YAML::Key << "energy" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "alpha" << YAML::Value << c.elastic.alpha;
  out << YAML::Key << "eta" << YAML::Value << c.elastic.eta;
  out << YAML::Key << "mu" << YAML::Value << c.elastic.mu;
  out << YAML::Key << "lambda" << YAML::Value << c.elastic.lambda;
  out << YAML::Key << "epsilon" << YAML::Value << c.elastic.epsilon;
  out << YAML::Key << "bending" << YAML::Value
      << (c.elastic.bending == BendingModel::kCosine ? "cosine" : "discrete_shells");
  out << YAML::EndMap;
  out << YAML::Key << "schedule" << YAML::Value << YAML::BeginMap;
  schedule("beta", c.beta);
  schedule("gamma", c.gamma);
  if (c.eta_scheduled) schedule("eta", c.eta);
  out << YAML::EndMap;
  out << YAML::Key << "iterations" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "max" << YAML::Value << c.max_iterations;
  out << YAML::Key << "relative_tolerance" << YAML::Value << c.relative_tolerance;
  out << YAML::Key << "patience" << YAML::Value << c.patience;
  out << YAML::Key << "max_failed_steps" << YAML::Value << c.max_failed_steps;
  out << YAML::EndMap;
  out << YAML::Key << "solver" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "path" << YAML::Value << (c.solver.path == SolverPath::kLbfgs ? "lbfgs" : "lm");
  out << YAML::Key << "lbfgs_max_iterations" << YAML::Value << c.solver.max_iterations;
  out << YAML::Key << "lm_max_iterations" << YAML::Value << c.solver.lm_max_iterations;
  out << YAML::Key << "linear_solver" << YAML::Value
      << (c.solver.linear_solver == StepSolverOptions::LinearSolver::kSparseCholesky ? "cholesky" : "cg");
  out << YAML::Key << "max_linear_iterations" << YAML::Value << c.solver.max_linear_iterations;
  out << YAML::Key << "initial_trust_region_radius" << YAML::Value << c.solver.initial_trust_region_radius;
  out << YAML::Key << "gradient_tolerance" << YAML::Value << c.solver.gradient_tolerance;
  out << YAML::Key << "function_tolerance" << YAML::Value << c.solver.function_tolerance;
  out << YAML::EndMap;
  out << YAML::Key << "threads" << YAML::Value << c.threads;
  out << YAML::Key << "output" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "directory" << YAML::Value << c.output_directory;
  out << YAML::Key << "checkpoint_interval" << YAML::Value << c.checkpoint_interval;
  out << YAML::Key << "panel" << YAML::Value << c.write_panel;
  out << YAML::Key << "progress" << YAML::Value << c.progress;
  out << YAML::EndMap;
  out << YAML::Key << "ground_truth" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << c.ground_truth.type;
  out << YAML::Key << "source" << YAML::Value << c.ground_truth.source;
  out << YAML::Key << "target" << YAML::Value << c.ground_truth.target;
  out << YAML::Key << "target_symmetric" << YAML::Value << c.ground_truth.target_symmetric;
  out << YAML::Key << "find_symmetric" << YAML::Value << c.ground_truth.find_symmetric;
  out << YAML::Key << "skip_landmarks" << YAML::Value << c.ground_truth.skip_landmarks;
  out << YAML::EndMap;
  if (!c.multiscale.levels.empty()) {  // only when used, so single-level configs resolve as before
    out << YAML::Key << "multiscale" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "levels" << YAML::Value << YAML::Flow << c.multiscale.levels;
    out << YAML::Key << "iterations" << YAML::Value << YAML::Flow << c.multiscale.iterations;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string ConfigReference() {
  return R"(Configuration fields (YAML; every field optional except source and target;
paths are relative to the config file; unknown keys are errors):
  source, target            mesh files (OFF, OBJ, PLY)
  model                     bijective (default; paper eq. 6) | injective (eq. 4)
  unit_area                 true (default): scale both meshes to unit area (paper §5.2);
                            false: partial matching, alpha/s, beta and gamma/(s·s̃) (paper §6.2)
  initial_map.method        nearest (default) | map_file | vertex_map | spectral (functional
                            map + ZoomOut, needs landmarks) | orbifold (orbifold Tutte, 3 or 4
                            landmark cones, closed genus-0 meshes)
  initial_map.file          P for map_file (libmatch map) or vertex_map (one target id per line)
  initial_map.reverse_file  Q for map_file (default: nearest-point projection of the target)
  initial_map.one_based     vertex_map ids are 1-based (default false)
  initial_map.align         none (default) | icp | landmarks | landmarks+icp: rigid alignment
                            of the source before nearest-point
  initial_map.allow_reflection  may that alignment mirror the source (default false)
  initial_map.orbifold      442 (default; 3 cones) | 2222 (4 cones)
  initial_map.landmarks     landmark pairs file ("source_vertex target_vertex", 0-based)
  initial_map.source_landmarks, initial_map.target_landmarks
                            two .vts files (SHREC'07 or FAUST_r) whose line k correspond
  initial_map.landmark_lines  0-based lines of the .vts files to use (default: all)
  initial_map.spectral.fmap_size      size of the fitted functional map (default 35)
  initial_map.spectral.zoomout        refine it with ZoomOut (default true)
  initial_map.spectral.zoomout_start, .zoomout_end, .zoomout_step
                            ZoomOut grows the basis from start to end eigenfunctions, step at a
                            time (default 20, 150, 2)
  initial_map.spectral.landmark_guidance  none (default) | moderate | strong: ZoomOut also
                            matches landmark distances and landmark-aligned positions, and pins
                            the landmarks (docs/init.md) | select: all three, keeping the maps
                            with the smallest round-trip error (no ground truth used)
  energy.alpha              membrane weight (default 20)
  energy.eta                bending weight (default 0.01)
  energy.mu, energy.lambda  Lamé coefficients (default 1, 1)
  energy.epsilon            det G below which -log continues linearly (default 1e-4)
  energy.bending            cosine (default; eq. 9) | discrete_shells (eq. 8)
  schedule.beta             mismatch weight schedule (default linear 1e3 -> 2e5 over 200 it.)
  schedule.gamma            reversibility weight schedule (default constant 2e4)
  schedule.eta              optional bending weight schedule (default constant energy.eta)
                            each schedule: {kind: constant, value: V} or
                            {kind: linear|geometric, start: A, end: B, iterations: N}
  iterations.max            outer iterations K (default 300)
  iterations.relative_tolerance  stop when the relative energy decrease stays below this
                            (default 1e-5) for iterations.patience (default 3) outer iterations,
                            once all schedules are at their final value
  iterations.max_failed_steps  consecutive rejected steps before the run fails (default 5)
  solver.path               lm (default; Levenberg-Marquardt) | lbfgs (the paper's quasi-Newton)
  solver.lbfgs_max_iterations  inner L-BFGS iterations per step (default 50)
  solver.lm_max_iterations  inner LM iterations per step (default 3)
  solver.linear_solver      LM's linear solver: cholesky (default; sparse Cholesky of JᵀJ,
                            SuiteSparse) | cg (conjugate gradients on the normal equations)
  solver.max_linear_iterations  cg iterations per LM iteration (default 10)
  solver.initial_trust_region_radius  LM's trust-region radius for the first step of a run
                            (default 1e4); later steps start from the radius the previous one ended with
  solver.gradient_tolerance (default 1e-8), solver.function_tolerance (default 1e-9)
  threads                   worker threads, 0 = all cores (default 0)
  output.directory          where results go (default out/<config name>; --output overrides)
  output.checkpoint_interval  outer iterations between checkpoints, 0 = never (default 25)
  output.panel              write the pictures (default true): panel.png (target | initial | result),
                            the source textured through the map (source_textured.obj + .mtl + PNG)
                            and the target's normals carried to the source (source_normals.ply)
  output.progress           print per-iteration progress (default true)
  ground_truth.type         none (default) | vts (FAUST_r, 1-based, line k <-> line k) |
                            landmarks (SHREC'07 "vid x y z", 0-based) | v2v (one 0-based target
                            vertex per source vertex) | map (a libmatch surface map file)
  ground_truth.source, ground_truth.target  the ground-truth files (v2v, map: source only)
  ground_truth.target_symmetric  FAUST .sym.vts of the target, to detect left/right flips
  ground_truth.find_symmetric    vts: use TARGET.sym.vts beside TARGET.vts when present (default true)
  ground_truth.skip_landmarks    landmarks lines left out of the error (they fed the initializer)
  multiscale.levels         vertex counts of coarser levels, coarsest first, e.g. [2000, 10000]
                            (default []: one level). Levels are edge-collapse simplifications
                            keeping landmark vertices; the full meshes are always the last level
  multiscale.iterations     outer iterations per level, full meshes last (default 40 at the
                            coarsest level, 15 at each later one). The coarsest level runs the
                            schedules compressed into its first 2/3; later levels run at their
                            final values (docs/multiscale.md)
)";
}

}  // namespace libmatch
