#include "libmatch/driver/config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "libmatch/driver/config_inputs.h"
#include "libmatch/init/init_choices.h"
#include "libmatch/util/error.h"
#include "libmatch/util/parse.h"

namespace libmatch {
namespace {

namespace fs = std::filesystem;

constexpr int kIntMax = std::numeric_limits<int>::max();

// Where a value came from, for error messages: "FILE:LINE: key why", or "--set key=value: key why"
// when the key (or a section containing it) was set on the command line.
class Origin {
 public:
  Origin(std::string file, std::map<std::string, std::string> overrides)
      : file_(std::move(file)), overrides_(std::move(overrides)) {}

  // "KEY why", at the key's origin.
  [[noreturn]] void Fail(const std::string& key, const YAML::Node& node,
                         const std::string& why) const {
    Throw(key, node, key + " " + why);
  }
  [[noreturn]] void Throw(const std::string& key, const YAML::Node& node,
                          const std::string& message) const {
    // The key, a section holding it, or a section an override created on its way to a deeper key.
    for (const auto& [k, assignment] : overrides_)
      if (k == key || key.rfind(k + ".", 0) == 0 ||
          (k.rfind(key + ".", 0) == 0 && node.Mark().is_null()))
        throw InputError("--set " + assignment + ": " + message);
    throw InputError(file_ + ":" + std::to_string(node.Mark().line + 1) + ": " + message);
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::map<std::string, std::string> overrides_;  // key -> "key=value" as given
};

// One configuration field: its dotted key, its documentation, how to read it from a YAML node
// and how to write it back. The table of these (Fields()) drives LoadMatchConfig, ConfigToYaml and
// ConfigReference, so the three cannot disagree.
struct Field {
  std::string key;
  std::string doc;
  std::function<void(const YAML::Node&, MatchConfig&, const Origin&)> read;
  std::function<YAML::Node(const MatchConfig&)> write;  // an undefined node: nothing to write
  bool is_section_value = false;                        // the value is a mapping (schedules)
};

// Field accessors are written `[](MatchConfig& c) -> T& { return c.member; }`.
#define LIBMATCH_FIELD(member) [](MatchConfig& c) -> decltype(auto) { return (c.member); }

std::string Text(const YAML::Node& n, const std::string& key, const Origin& origin) {
  if (!n.IsScalar()) origin.Fail(key, n, "must be a single value");
  return n.Scalar();
}

template <typename Get>
Field BoolField(std::string key, Get get, std::string doc) {
  Field f{key, std::move(doc), {}, {}};
  f.read = [key, get](const YAML::Node& n, MatchConfig& c, const Origin& o) {
    Text(n, key, o);
    try {
      get(c) = n.as<bool>();
    } catch (const YAML::Exception&) {
      o.Fail(key, n, "expected true or false, got '" + n.Scalar() + "'");
    }
  };
  f.write = [get](const MatchConfig& c) { return YAML::Node(get(const_cast<MatchConfig&>(c))); };
  return f;
}

template <typename Get>
Field IntField(std::string key, Get get, long long min, long long max, std::string doc) {
  Field f{key, std::move(doc), {}, {}};
  f.read = [key, get, min, max](const YAML::Node& n, MatchConfig& c, const Origin& o) {
    long long v = 0;
    const std::string text = Text(n, key, o);
    if (!TryParseInteger(text, &v) || v < min || v > max)
      o.Fail(
          key, n,
          "must be an integer " +
              (max == kIntMax ? "≥ " + std::to_string(min)
                              : "in [" + std::to_string(min) + ", " + std::to_string(max) + "]") +
              ", got '" + text + "'");
    get(c) = static_cast<int>(v);
  };
  f.write = [get](const MatchConfig& c) { return YAML::Node(get(const_cast<MatchConfig&>(c))); };
  return f;
}

// A finite number ≥ min (> min when `exclusive`).
template <typename Get>
Field NumberField(std::string key, Get get, double min, bool exclusive, std::string doc) {
  Field f{key, std::move(doc), {}, {}};
  f.read = [key, get, min, exclusive](const YAML::Node& n, MatchConfig& c, const Origin& o) {
    double v = 0;
    const std::string text = Text(n, key, o);
    std::ostringstream bound;
    bound << (exclusive ? "> " : "≥ ") << min;
    if (!TryParseDouble(text, &v) || !std::isfinite(v) || v < min || (exclusive && v == min))
      o.Fail(key, n, "must be a finite number " + bound.str() + ", got '" + text + "'");
    get(c) = v;
  };
  f.write = [get](const MatchConfig& c) { return YAML::Node(get(const_cast<MatchConfig&>(c))); };
  return f;
}

// A number in (0, 1].
template <typename Get>
Field FractionField(std::string key, Get get, std::string doc) {
  Field f{key, std::move(doc), {}, {}};
  f.read = [key, get](const YAML::Node& n, MatchConfig& c, const Origin& o) {
    double v = 0;
    const std::string text = Text(n, key, o);
    if (!TryParseDouble(text, &v) || !(v > 0 && v <= 1))
      o.Fail(key, n, "must be a number in (0, 1], got '" + text + "'");
    get(c) = v;
  };
  f.write = [get](const MatchConfig& c) { return YAML::Node(get(const_cast<MatchConfig&>(c))); };
  return f;
}

template <typename Get>
Field TextField(std::string key, Get get, std::string doc) {
  Field f{key, std::move(doc), {}, {}};
  f.read = [key, get](const YAML::Node& n, MatchConfig& c, const Origin& o) {
    get(c) = Text(n, key, o);
  };
  f.write = [get](const MatchConfig& c) { return YAML::Node(get(const_cast<MatchConfig&>(c))); };
  return f;
}

std::string ChoiceText(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : " | ") + n;
  return list + ": ";
}

// A string field limited to `choices` (kept as text in MatchConfig).
template <typename Get>
Field NameField(std::string key, Get get, std::function<std::vector<std::string>()> choices,
                std::string doc) {
  Field f{key, std::move(doc), {}, {}};
  f.read = [key, get, choices](const YAML::Node& n, MatchConfig& c, const Origin& o) {
    const std::string text = Text(n, key, o);
    std::string list;
    for (const std::string& name : choices()) {
      if (name == text) {
        get(c) = text;
        return;
      }
      list += (list.empty() ? "" : ", ") + name;
    }
    o.Fail(key, n, "must be one of " + list + ", got '" + text + "'");
  };
  f.write = [get](const MatchConfig& c) { return YAML::Node(get(const_cast<MatchConfig&>(c))); };
  f.doc = ChoiceText(choices()) + f.doc;
  return f;
}

// An enum field with its choice table.
template <typename E, typename Get>
Field EnumField(std::string key, Get get, const std::vector<Choice<E>>& choices, std::string doc) {
  Field f{key, std::move(doc), {}, {}};
  f.read = [key, get, &choices](const YAML::Node& n, MatchConfig& c, const Origin& o) {
    const std::string text = Text(n, key, o);
    for (const Choice<E>& choice : choices)
      if (text == choice.name) {
        get(c) = choice.value;
        return;
      }
    o.Fail(key, n, "must be one of " + ChoiceList(choices, ", ") + ", got '" + text + "'");
  };
  f.write = [get, &choices](const MatchConfig& c) {
    return YAML::Node(ChoiceName(get(const_cast<MatchConfig&>(c)), choices));
  };
  f.doc = ChoiceList(choices) + ": " + f.doc;
  return f;
}

template <typename Get>
Field IntListField(std::string key, Get get, int min, std::string doc) {
  Field f{key, std::move(doc), {}, {}};
  f.read = [key, get, min](const YAML::Node& n, MatchConfig& c, const Origin& o) {
    if (!n.IsSequence()) o.Fail(key, n, "must be a list of integers, e.g. [0, 1, 2]");
    std::vector<int>& list = get(c);
    list.clear();
    for (const YAML::Node& item : n) {
      long long v = 0;
      if (!item.IsScalar() || !TryParseInteger(item.Scalar(), &v) || v < min || v > kIntMax)
        o.Fail(key, item,
               "must be a list of integers ≥ " + std::to_string(min) + ", got '" +
                   (item.IsScalar() ? item.Scalar() : std::string("(not a value)")) + "'");
      list.push_back(static_cast<int>(v));
    }
  };
  f.write = [get](const MatchConfig& c) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const int v : get(const_cast<MatchConfig&>(c))) list.push_back(v);
    list.SetStyle(YAML::EmitterStyle::Flow);
    return list;
  };
  return f;
}

const std::vector<Choice<Schedule::Kind>>& ScheduleKinds() {
  static const std::vector<Choice<Schedule::Kind>> kinds = {
      {"constant", Schedule::Kind::kConstant},
      {"linear", Schedule::Kind::kLinear},
      {"geometric", Schedule::Kind::kGeometric}};
  return kinds;
}

// {kind: constant, value: V} or {kind: linear|geometric, start: A, end: B, iterations: N, from: K}
// (from optional). `present` (optional) records that the config gave the schedule.
template <typename Get>
Field ScheduleField(std::string key, Get get, bool* (*present)(MatchConfig&), std::string doc) {
  Field f{key, std::move(doc), {}, {}, true};
  f.read = [key, get, present](const YAML::Node& n, MatchConfig& c, const Origin& o) {
    if (!n.IsMap()) o.Fail(key, n, "must be a mapping {kind: ..., ...}");
    Schedule& s = get(c);
    if (present) *present(c) = true;
    std::string kind = ChoiceName(s.kind, ScheduleKinds());
    if (n["kind"]) kind = Text(n["kind"], key + ".kind", o);
    const std::set<std::string> keys =
        kind == "constant" ? std::set<std::string>{"kind", "value"}
                           : std::set<std::string>{"kind", "start", "end", "iterations", "from"};
    for (const auto& kv : n) {
      const std::string sub = key + "." + kv.first.Scalar();
      if (!keys.count(kv.first.Scalar()))
        o.Fail(sub, kv.first, "is not a field of a " + kind + " schedule");
    }
    auto number = [&](const char* name, double* value) {
      const YAML::Node v = n[name];
      if (!v) return;
      const std::string text = Text(v, key + "." + name, o);
      if (!TryParseDouble(text, value) || !std::isfinite(*value) || *value < 0)
        o.Fail(key + "." + name, v, "must be a finite number ≥ 0, got '" + text + "'");
    };
    if (kind == "constant") {
      double value = s.start;
      number("value", &value);
      s = Schedule::Constant(value);
      return;
    }
    if (kind != "linear" && kind != "geometric")
      o.Fail(key + ".kind", n["kind"],
             "must be one of " + ChoiceList(ScheduleKinds(), ", ") + ", got '" + kind + "'");
    s.kind = kind == "linear" ? Schedule::Kind::kLinear : Schedule::Kind::kGeometric;
    number("start", &s.start);
    number("end", &s.end);
    auto integer = [&](const char* name, long long least, int* value) {
      const YAML::Node v = n[name];
      if (!v) return;
      long long parsed = 0;
      const std::string text = Text(v, key + "." + name, o);
      if (!TryParseInteger(text, &parsed) || parsed < least || parsed > kIntMax)
        o.Fail(key + "." + name, v,
               "must be an integer ≥ " + std::to_string(least) + ", got '" + text + "'");
      *value = static_cast<int>(parsed);
    };
    integer("iterations", 1, &s.ramp_iterations);
    integer("from", 0, &s.from);
    if (s.kind == Schedule::Kind::kGeometric && !(s.start > 0 && s.end > 0))
      o.Fail(key, n, "is geometric and needs start, end > 0");
  };
  f.write = [get, present](const MatchConfig& c) {
    MatchConfig& m = const_cast<MatchConfig&>(c);
    if (present && !*present(m)) return YAML::Node(YAML::NodeType::Undefined);
    const Schedule& s = get(m);
    YAML::Node node;
    node["kind"] = ChoiceName(s.kind, ScheduleKinds());
    if (s.kind == Schedule::Kind::kConstant) {
      node["value"] = s.start;
    } else {
      node["start"] = s.start;
      node["end"] = s.end;
      node["iterations"] = s.ramp_iterations;
      if (s.from > 0) node["from"] = s.from;
    }
    return node;
  };
  return f;
}

std::vector<std::string> InitialMapMethods() {
  // The driver's own (read from files) plus every built-in initializer.
  std::vector<std::string> names = {"map_file", "vertex_map"};
  for (const auto& c : InitMethodChoices()) names.push_back(c.name);
  return names;
}

template <typename E>
std::vector<std::string> Names(const std::vector<Choice<E>>& choices) {
  std::vector<std::string> names;
  for (const auto& c : choices) names.push_back(c.name);
  return names;
}

const std::vector<Choice<MatchModel>>& ModelChoices() {
  static const std::vector<Choice<MatchModel>> c = {{"injective", MatchModel::kInjective},
                                                    {"bijective", MatchModel::kBijective}};
  return c;
}
const std::vector<Choice<BendingModel>>& BendingChoices() {
  static const std::vector<Choice<BendingModel>> c = {
      {"cosine", BendingModel::kCosine}, {"discrete_shells", BendingModel::kDiscreteShells}};
  return c;
}
const std::vector<Choice<CurvatureEstimator>>& CurvatureEstimatorChoices() {
  static const std::vector<Choice<CurvatureEstimator>> c = {
      {"cotangent", CurvatureEstimator::kCotangent}, {"robust", CurvatureEstimator::kRobust}};
  return c;
}
const std::vector<Choice<CollapseCost>>& CollapseCostChoices() {
  static const std::vector<Choice<CollapseCost>> c = {{"quadric", CollapseCost::kQuadric},
                                                      {"edge_length", CollapseCost::kEdgeLength}};
  return c;
}
const std::vector<Choice<DeformationModel>>& DeformationModelChoices() {
  static const std::vector<Choice<DeformationModel>> c = {
      {"elastic", DeformationModel::kElastic}, {"harmonic", DeformationModel::kHarmonic}};
  return c;
}
const std::vector<Choice<SolverPath>>& SolverPathChoices() {
  static const std::vector<Choice<SolverPath>> c = {{"lm", SolverPath::kLevenbergMarquardt},
                                                    {"lbfgs", SolverPath::kLbfgs}};
  return c;
}
const std::vector<Choice<StepSolverOptions::LinearSolver>>& LinearSolverChoices() {
  static const std::vector<Choice<StepSolverOptions::LinearSolver>> c = {
      {"cholesky", StepSolverOptions::LinearSolver::kSparseCholesky},
      {"cg", StepSolverOptions::LinearSolver::kConjugateGradients}};
  return c;
}

bool* EtaScheduled(MatchConfig& c) { return &c.eta_scheduled; }

// A multiscale field is written only when levels are configured, so single-level configs (and
// their checkpoint fingerprints) resolve as before multiscale existed.
Field WhenMultiscale(Field f) {
  f.write = [write = f.write](const MatchConfig& c) {
    return c.multiscale.levels.empty() ? YAML::Node(YAML::NodeType::Undefined) : write(c);
  };
  return f;
}

// Every field, in the order of the saved config.yaml and of the reference.
const std::vector<Field>& Fields() {
  static const std::vector<Field> fields = {
      TextField("source", LIBMATCH_FIELD(source), "the source mesh (OFF, OBJ, PLY); required"),
      TextField("target", LIBMATCH_FIELD(target), "the target mesh (OFF, OBJ, PLY); required"),
      EnumField("model", LIBMATCH_FIELD(model), ModelChoices(),
                "the bijective model (paper eq. 6) or the injective one (eq. 4)"),
      BoolField(
          "unit_area", LIBMATCH_FIELD(unit_area),
          "true: scale both meshes to unit area (paper §5.2); false: partial matching, alpha/s, "
          "beta and gamma/(s·s̃) (paper §6.2)"),
      NameField(
          "initial_map.method", LIBMATCH_FIELD(initial_map.method), InitialMapMethods,
          "P read from initial_map.file (a libmatch map, or a vertex map: one target id per "
          "line), or built: nearest point after initial_map.align, spectral (functional map + "
          "ZoomOut, needs landmarks), orbifold (orbifold Tutte, 3 or 4 landmark cones, closed "
          "genus-0 meshes), hot (hyperbolic orbifold Tutte, every landmark a cone, at least 3, "
          "closed genus-0 meshes), hot_or_spectral (both, keeping the smaller round-trip error), "
          "hot_zoomout (hot refined by ZoomOut from zoomout_start to zoomout_end, with the "
          "spectral landmark guidance none, moderate or strong)"),
      TextField("initial_map.file", LIBMATCH_FIELD(initial_map.file),
                "P for map_file or vertex_map"),
      TextField("initial_map.reverse_file", LIBMATCH_FIELD(initial_map.reverse_file),
                "Q for map_file (empty: nearest-point projection of the target)"),
      BoolField("initial_map.one_based", LIBMATCH_FIELD(initial_map.one_based),
                "vertex_map ids are 1-based"),
      NameField(
          "initial_map.align", LIBMATCH_FIELD(initial_map.align),
          [] { return Names(AlignmentChoices()); },
          "rigid alignment of the source before nearest-point"),
      BoolField("initial_map.allow_reflection", LIBMATCH_FIELD(initial_map.allow_reflection),
                "may that alignment mirror the source"),
      NameField(
          "initial_map.orbifold", LIBMATCH_FIELD(initial_map.orbifold),
          [] { return Names(OrbifoldChoices()); }, "3 cones (4,4,2) or 4 cones (2,2,2,2)"),
      TextField("initial_map.landmarks", LIBMATCH_FIELD(initial_map.landmarks),
                "landmark pairs file (\"source_vertex target_vertex\" per line, 0-based ids)"),
      TextField(
          "initial_map.source_landmarks", LIBMATCH_FIELD(initial_map.source_landmarks),
          "with target_landmarks: two .vts files (SHREC'07 or FAUST_r) whose line k correspond"),
      TextField("initial_map.target_landmarks", LIBMATCH_FIELD(initial_map.target_landmarks),
                "see source_landmarks"),
      IntListField("initial_map.landmark_lines", LIBMATCH_FIELD(initial_map.landmark_lines), 0,
                   "which .vts lines to use, 0-based (the first landmark is line 0; init-map "
                   "--landmark-lines alike); empty: all"),
      IntField("initial_map.spectral.fmap_size", LIBMATCH_FIELD(initial_map.spectral.num_eigs_fmap),
               2, 100000, "size of the fitted functional map"),
      BoolField("initial_map.spectral.zoomout", LIBMATCH_FIELD(initial_map.spectral.zoomout),
                "refine it with ZoomOut"),
      IntField("initial_map.spectral.zoomout_start",
               LIBMATCH_FIELD(initial_map.spectral.zoomout_start), 1, 100000,
               "ZoomOut's first basis size (≤ fmap_size)"),
      IntField("initial_map.spectral.zoomout_end", LIBMATCH_FIELD(initial_map.spectral.zoomout_end),
               1, 100000, "ZoomOut's last basis size (≥ zoomout_start)"),
      IntField("initial_map.spectral.zoomout_step",
               LIBMATCH_FIELD(initial_map.spectral.zoomout_step), 1, 100000,
               "basis growth per ZoomOut iteration"),
      NumberField("initial_map.spectral.orientation_weight",
                  LIBMATCH_FIELD(initial_map.spectral.fmap.orientation_weight), 0, false,
                  "weight of the orientation-preserving term of the functional-map fit (Ren et "
                  "al. 2018: commutativity with the descriptors' operators <n x grad d, grad u>, "
                  "whose sign a mirror reverses; docs/init.md); 0: off; for spectral and "
                  "hot_or_spectral, other methods refuse it; init-map --orientation-weight alike"),
      NameField(
          "initial_map.spectral.landmark_guidance", LIBMATCH_FIELD(initial_map.landmark_guidance),
          [] { return Names(LandmarkGuidanceChoices()); },
          "moderate and strong: ZoomOut also matches landmark distances and landmark-aligned "
          "positions and pins the landmarks (docs/init.md); select: all three, keeping the maps "
          "with the smallest round-trip error x (1 + 4 x flipped fraction) among those not "
          "mirrored (no ground truth used); for spectral, "
          "hot_or_spectral and hot_zoomout (not select), other methods refuse all but none; "
          "init-map --landmark-guidance alike"),
      BoolField("initial_map.hot.protrusion_cones",
                LIBMATCH_FIELD(initial_map.protrusion_cones.enabled),
                "hot: also cones at the matched tips of protrusions far from every landmark "
                "(an arm without a landmark is crushed otherwise; docs/init.md)"),
      NumberField("initial_map.hot.protrusion_prominence",
                  LIBMATCH_FIELD(initial_map.protrusion_cones.min_prominence), 0, true,
                  "least prominence of a protrusion tip (distance-to-landmarks persistence), in "
                  "sqrt(area) units"),
      NumberField("initial_map.hot.protrusion_mismatch",
                  LIBMATCH_FIELD(initial_map.protrusion_cones.max_mismatch), 0, true,
                  "largest relative difference of two tips' landmark distances for a pair"),
      BoolField(
          "initial_map.hot.protrusion_guide",
          LIBMATCH_FIELD(initial_map.protrusion_cones.spectral_guide),
          "hot: tip pairs arbitrated by the spectral maps of landmark guidance select, computed "
          "when both meshes have candidate tips (false: the landmark distances alone; "
          "docs/init.md)"),
      NumberField("initial_map.hot.protrusion_guide_distance",
                  LIBMATCH_FIELD(initial_map.protrusion_cones.max_guide_distance), 0, true,
                  "largest distance of a tip to its partner's image under the guide, in "
                  "sqrt(area) units"),
      NumberField("initial_map.hot.zoomout_anchor",
                  LIBMATCH_FIELD(initial_map.hot_zoomout.anchor_weight), 0, false,
                  "hot_zoomout: weight of each vertex's HOT image position in ZoomOut's "
                  "point-to-point steps, keeping the refinement at HOT's layout (0: none; "
                  "init-map --hot-anchor)"),
      NumberField("energy.alpha", LIBMATCH_FIELD(elastic.alpha), 0, false, "membrane weight"),
      NumberField("energy.eta", LIBMATCH_FIELD(elastic.eta), 0, false, "bending weight"),
      NumberField("energy.mu", LIBMATCH_FIELD(elastic.mu), 0, false, "Lamé coefficient mu"),
      NumberField("energy.lambda", LIBMATCH_FIELD(elastic.lambda), 0, false,
                  "Lamé coefficient lambda"),
      NumberField("energy.epsilon", LIBMATCH_FIELD(elastic.epsilon), 0, true,
                  "det G below which -log continues linearly"),
      EnumField("energy.bending", LIBMATCH_FIELD(elastic.bending), BendingChoices(),
                "the cosine bending energy (eq. 9) or discrete shells (eq. 8)"),
      EnumField(
          "energy.model", LIBMATCH_FIELD(elastic.model), DeformationModelChoices(),
          "elastic: W_def, the thin shell; harmonic: alpha times the Dirichlet energy in place "
          "of W_def, no bending (the RHM-style baseline, same mismatch, reversibility, "
          "projection and schedules)"),
      NumberField("energy.fold_weight", LIBMATCH_FIELD(elastic.fold_weight), 0, false,
                  "weight of the fold penalty on deformed triangles whose normal opposes the other "
                  "surface's normal where they map (0 = off)"),
      NumberField("energy.fold_margin", LIBMATCH_FIELD(elastic.fold_margin), -1e300, false,
                  "signed area ratio along that normal below which the fold penalty acts (and "
                  "iterations.fold_guard stops steps shrinking triangles)"),
      NumberField("energy.mismatch_tangential", LIBMATCH_FIELD(elastic.mismatch_tangential), 0,
                  true,
                  "weight in (0, 1] of the deformed vertices' offset along the other surface in "
                  "the mismatch term, relative to the offset across it (1: the paper's term; < 1: "
                  "vertices slide along the surface within a deformation step, point-to-plane)"),
      NumberField("energy.landmark_weight", LIBMATCH_FIELD(landmark_weight), 0, false,
                  "soft landmark anchors during refinement: the initial_map landmarks pull the "
                  "deformed meshes with this weight, unit-area units (0 = off)"),
      NumberField("energy.curvature_feature_weight", LIBMATCH_FIELD(curvature_feature_weight), 0,
                  false,
                  "beyond the paper: weight w of a signed mean-curvature channel in the P- and "
                  "Q-steps, + w*beta*|P H~ - H|^2 per row (H at unit area, computed once per "
                  "run; docs/nonisometric.md; 0 = off)"),
      EnumField("energy.curvature_feature_estimator", LIBMATCH_FIELD(curvature_feature_estimator),
                CurvatureEstimatorChoices(),
                "the mean-curvature estimator of that channel (eval/curvature.h)"),
      FractionField(
          "energy.curvature_feature_quantile", LIBMATCH_FIELD(curvature_feature_quantile),
          "the curvature feature (of that channel and of curvature_alignment_weight) is each "
          "mesh's H clamped to +- this quantile of its |H|, in (0, 1] (1: unclamped); the "
          "channel needs the clamp, so that crease and sliver extremes pull no row across the "
          "mesh; the alignment's slide is local and clamped, so it may see them"),
      IntField("energy.curvature_feature_smoothing", LIBMATCH_FIELD(curvature_feature_smoothing), 0,
               1000, "then rounds of 1-ring averaging of that H (0: none)"),
      IntField("energy.curvature_feature_late_from", LIBMATCH_FIELD(curvature_feature_late_from),
               -1, kIntMax,
               "outer iteration (0-based) from which the feature uses "
               "curvature_feature_late_smoothing rounds instead (coarse to fine; -1: never)"),
      IntField("energy.curvature_feature_late_smoothing",
               LIBMATCH_FIELD(curvature_feature_late_smoothing), 0, 1000,
               "the feature's 1-ring averaging rounds from curvature_feature_late_from on"),
      BoolField("energy.curvature_feature_fade", LIBMATCH_FIELD(curvature_feature_fade),
                "that channel's weight is w*beta of the first iteration throughout (fading "
                "against the mismatch as beta ramps up) instead of w*beta"),
      NumberField("energy.curvature_alignment_weight", LIBMATCH_FIELD(curvature_alignment_weight),
                  0, false,
                  "beyond the paper: weight w_y of the same curvature feature in the deformation "
                  "steps, + w_y*beta*m_i*(H~(a_i) + g_i.(y_i - a_i) - H_i)^2 per vertex (the "
                  "linear model of the other mesh's H~ at the anchor a_i, g_i its gradient there; "
                  "independent of curvature_feature_weight; docs/nonisometric.md; 0 = off)"),
      NumberField("energy.curvature_alignment_radius", LIBMATCH_FIELD(curvature_alignment_radius),
                  0, true,
                  "that term's slide along g_i is clamped to +- this many mean edge lengths of the "
                  "other mesh (where the linear model holds)"),
      ScheduleField("schedule.beta", LIBMATCH_FIELD(beta), nullptr, "mismatch weight schedule"),
      ScheduleField("schedule.gamma", LIBMATCH_FIELD(gamma), nullptr,
                    "reversibility weight schedule"),
      ScheduleField("schedule.eta", LIBMATCH_FIELD(eta), EtaScheduled,
                    "bending weight schedule (absent: constant energy.eta)"),
      IntField("iterations.max", LIBMATCH_FIELD(max_iterations), 0, kIntMax, "outer iterations K"),
      NumberField("iterations.relative_tolerance", LIBMATCH_FIELD(relative_tolerance), 0, false,
                  "stop when the relative energy decrease stays below this for iterations.patience "
                  "outer iterations, once all schedules are at their final value"),
      IntField("iterations.patience", LIBMATCH_FIELD(patience), 1, kIntMax,
               "see relative_tolerance"),
      IntField("iterations.max_failed_steps", LIBMATCH_FIELD(max_failed_steps), 1, kIntMax,
               "consecutive rejected steps before the run fails (exit code 3)"),
      BoolField("iterations.final_projection", LIBMATCH_FIELD(final_projection),
                "read the maps out by projecting the final deformed meshes once more (false: the "
                "last iteration's projection steps)"),
      NumberField("iterations.final_projection_curvature_scale",
                  LIBMATCH_FIELD(final_projection_curvature_scale), 0, false,
                  "with iterations.final_projection: the curvature feature channel's weight in "
                  "that read-out, as a multiple of its weight in the iterations (1: the same; 0: "
                  "the plain projection of the final deformed meshes, which are as smooth as the "
                  "deformation; docs/nonisometric.md)"),
      IntField("iterations.fold_repair_rounds", LIBMATCH_FIELD(fold_repair_rounds), 0, kIntMax,
               "rounds of the local fold repair of the finished maps: the images of flipped or "
               "degenerate mapped triangles and a few rings around them are relaxed by averaging "
               "and projection onto the other mesh, kept only when they fold less (0 = off)"),
      BoolField("iterations.fold_guard", LIBMATCH_FIELD(fold_guard),
                "shorten each deformation step at the vertices of triangles it would fold or "
                "shrink below energy.fold_margin (triangles on or next to a fold are left to the "
                "fold penalty)"),
      BoolField("iterations.projection_guard", LIBMATCH_FIELD(projection_guard),
                "keep P and Q from having more flipped, or more flipped or degenerate, mapped "
                "triangles than the initial maps: a projection step (P, Q, the final read-out) "
                "that would is reset to the previous map at the corners of the triangles it made "
                "worse (ok < degenerate < flipped; against the majority for a mirrored map, whose "
                "steps are all held so)"),
      IntField("iterations.projection_guard_halvings", LIBMATCH_FIELD(projection_guard_halvings), 0,
               30,
               "with iterations.projection_guard: a row the guard would reset is first pulled "
               "halfway back, to the projection step's own re-projection of the point midway "
               "(in its R^6 embedding) between the previous map's image and the current one, up "
               "to this many times, and reset only when still making a triangle worse (0 = reset "
               "at once)"),
      EnumField("solver.path", LIBMATCH_FIELD(solver.path), SolverPathChoices(),
                "Levenberg-Marquardt or the paper's quasi-Newton L-BFGS"),
      IntField("solver.lbfgs_max_iterations", LIBMATCH_FIELD(solver.max_iterations), 1, kIntMax,
               "inner L-BFGS iterations per step"),
      IntField("solver.lm_max_iterations", LIBMATCH_FIELD(solver.lm_max_iterations), 1, kIntMax,
               "inner LM iterations per step"),
      EnumField(
          "solver.linear_solver", LIBMATCH_FIELD(solver.linear_solver), LinearSolverChoices(),
          "LM's linear solver: sparse Cholesky of JᵀJ (SuiteSparse) or conjugate gradients on "
          "the normal equations"),
      IntField("solver.max_linear_iterations", LIBMATCH_FIELD(solver.max_linear_iterations), 1,
               kIntMax, "cg iterations per LM iteration"),
      IntField("solver.final_stage.from", LIBMATCH_FIELD(solver_final_stage.from), -1, kIntMax,
               "outer iteration (0-based) from which the LM steps use the final_stage settings "
               "below instead of the three above, e.g. exact steps once a delayed eta schedule "
               "raises the bending weight (-1 = never)"),
      EnumField("solver.final_stage.linear_solver",
                LIBMATCH_FIELD(solver_final_stage.linear_solver), LinearSolverChoices(),
                "LM's linear solver in the final stage"),
      IntField("solver.final_stage.lm_max_iterations",
               LIBMATCH_FIELD(solver_final_stage.lm_max_iterations), 1, kIntMax,
               "inner LM iterations per step in the final stage"),
      IntField("solver.final_stage.max_linear_iterations",
               LIBMATCH_FIELD(solver_final_stage.max_linear_iterations), 1, kIntMax,
               "cg iterations per LM iteration in the final stage"),
      NumberField("solver.initial_trust_region_radius",
                  LIBMATCH_FIELD(solver.initial_trust_region_radius), 0, true,
                  "LM's trust-region radius for the first step of a run; later steps start "
                  "from the radius the previous one ended with"),
      NumberField("solver.gradient_tolerance", LIBMATCH_FIELD(solver.gradient_tolerance), 0, false,
                  "inner solver gradient tolerance"),
      NumberField("solver.function_tolerance", LIBMATCH_FIELD(solver.function_tolerance), 0, false,
                  "inner solver function tolerance"),
      BoolField("solver.reorder_meshes", LIBMATCH_FIELD(reorder_meshes),
                "solve on spatially renumbered meshes for cache locality (outputs keep the "
                "input numbering; the result then does not depend on it); false: the meshes as "
                "given, which reproduces runs of versions before the renumbering"),
      IntField("threads", LIBMATCH_FIELD(threads), 0, 1024, "worker threads, 0 = all cores"),
      TextField("output.directory", LIBMATCH_FIELD(output_directory),
                "where results go, relative to the working directory (empty: out/<config name>; "
                "--output overrides)"),
      IntField("output.checkpoint_interval", LIBMATCH_FIELD(checkpoint_interval), 0, kIntMax,
               "outer iterations between checkpoints, 0 = never"),
      IntField("output.diagnostics_interval", LIBMATCH_FIELD(diagnostics_interval), 0, kIntMax,
               "outer iterations between map diagnostics in log.csv (curvature error, flipped "
               "triangles and the large ones among them, area distortion of P and Q; also after "
               "the last iteration), 0 = never"),
      BoolField(
          "output.panel", LIBMATCH_FIELD(write_panel),
          "write the pictures: panel.png (target | initial | result), the source textured "
          "through the map (source_textured.obj + .mtl + PNG) and the target's normals carried "
          "to the source (source_normals.ply)"),
      BoolField("output.progress", LIBMATCH_FIELD(progress), "print per-iteration progress"),
      NameField(
          "ground_truth.type", LIBMATCH_FIELD(ground_truth.type),
          [] {
            return std::vector<std::string>{"none", "vts", "landmarks", "v2v", "map"};
          },
          "vts (FAUST_r, 1-based ids, line k <-> line k), landmarks (SHREC'07 \"vid x y z\", "
          "0-based), v2v (one 0-based target vertex per source vertex), map (a libmatch "
          "surface map file)"),
      TextField("ground_truth.source", LIBMATCH_FIELD(ground_truth.source),
                "the source's ground-truth file"),
      TextField("ground_truth.target", LIBMATCH_FIELD(ground_truth.target),
                "the target's ground-truth file (vts, landmarks)"),
      TextField("ground_truth.target_symmetric", LIBMATCH_FIELD(ground_truth.target_symmetric),
                "FAUST .sym.vts of the target, to detect left/right flips"),
      BoolField("ground_truth.find_symmetric", LIBMATCH_FIELD(ground_truth.find_symmetric),
                "vts: use TARGET.sym.vts beside TARGET.vts when present"),
      IntField("ground_truth.skip_landmarks", LIBMATCH_FIELD(ground_truth.skip_landmarks), 0,
               kIntMax,
               "landmarks: the first lines left out of the error (they fed the initializer)"),
      WhenMultiscale(IntListField(
          "multiscale.levels", LIBMATCH_FIELD(multiscale.levels), 4,
          "vertex counts of coarser levels, coarsest first, e.g. [2000, 10000] (empty: one "
          "level); levels are edge-collapse simplifications keeping landmark vertices, the "
          "full meshes are always the last level (docs/multiscale.md)")),
      WhenMultiscale(IntListField(
          "multiscale.iterations", LIBMATCH_FIELD(multiscale.iterations), 1,
          "outer iterations per level, full meshes last (empty: 40 at the coarsest level, 10 "
          "at each later one); the coarsest level runs the schedules compressed into its "
          "first 2/3, later levels run at their final values")),
      WhenMultiscale(IntField(
          "multiscale.initial_level", LIBMATCH_FIELD(multiscale.initial_level), -1, kIntMax,
          "the level the initial maps are computed on (0 = coarsest, the number of levels = the "
          "full meshes, -1 = the finest level with at most 10000 vertices, else the coarsest); "
          "map_file and vertex_map maps are read on the full meshes")),
      WhenMultiscale(EnumField(
          "multiscale.simplification", LIBMATCH_FIELD(multiscale.simplification),
          CollapseCostChoices(),
          "which edges collapse first: quadric (the smallest quadric error at the endpoint kept; "
          "keeps tips such as hands and feet) or edge_length (the shortest; the order before)")),
      WhenMultiscale(NumberField(
          "multiscale.landmark_weight", LIBMATCH_FIELD(multiscale.landmark_weight), 0, false,
          "soft landmark anchors on the coarser levels, as energy.landmark_weight (which acts "
          "on the full meshes); 0 = none")),
  };
  return fields;
}

#undef LIBMATCH_FIELD

// The config fields that name files (resolved against the config file's directory), and their keys.
const char* const kPathKeys[] = {"source",
                                 "target",
                                 "initial_map.file",
                                 "initial_map.reverse_file",
                                 "initial_map.landmarks",
                                 "initial_map.source_landmarks",
                                 "initial_map.target_landmarks",
                                 "ground_truth.source",
                                 "ground_truth.target",
                                 "ground_truth.target_symmetric"};
std::vector<std::string*> PathFields(MatchConfig& c) {
  return {&c.source,
          &c.target,
          &c.initial_map.file,
          &c.initial_map.reverse_file,
          &c.initial_map.landmarks,
          &c.initial_map.source_landmarks,
          &c.initial_map.target_landmarks,
          &c.ground_truth.source,
          &c.ground_truth.target,
          &c.ground_truth.target_symmetric};
}

std::vector<std::string> SplitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string k; std::getline(ss, k, '.');) parts.push_back(k);
  if (!key.empty() && key.back() == '.') parts.push_back("");
  return parts;
}

// Sets key.path=value in `root`, creating sections on the way; returns the key.
std::string ApplyOverride(YAML::Node root, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + assignment + ": cannot parse the value: " + e.msg);
  }
  const std::vector<std::string> keys = SplitKey(path);
  for (const std::string& k : keys)
    if (k.empty()) throw InputError("--set " + assignment + ": empty name in key '" + path + "'");
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < keys.size(); ++i) {
    YAML::Node next = chain.back()[keys[i]];
    if (next && !next.IsMap() && !next.IsNull())
      throw InputError("--set " + assignment + ": '" + keys[i] + "' is not a section");
    if (!next || next.IsNull()) chain.back()[keys[i]] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(chain.back()[keys[i]]);
  }
  chain.back()[keys.back()] = value;
  return path;
}

// Checks the tree's structure against the table: every key a field or a section of fields, no
// key twice in a mapping, sections are mappings. Calls visit(field, node) for every field given.
void Walk(const YAML::Node& node, const std::string& prefix, const Origin& origin,
          const std::function<void(const Field&, const YAML::Node&)>& visit) {
  std::map<std::string, int> seen;  // key -> line
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      origin.Fail(prefix.empty() ? "the document" : prefix, kv.first,
                  "has a key that is not a name");
    const std::string key = kv.first.Scalar();
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    const auto [it, inserted] = seen.emplace(key, kv.first.Mark().line + 1);
    if (!inserted)
      origin.Fail(name, kv.first,
                  "is given twice (first on line " + std::to_string(it->second) + ")");
    const Field* field = nullptr;
    bool section = false;
    for (const Field& f : Fields()) {
      if (f.key == name) field = &f;
      if (f.key.rfind(name + ".", 0) == 0) section = true;
    }
    if (field) {
      visit(*field, kv.second);
    } else if (section) {
      if (kv.second.IsNull()) continue;  // an empty section
      if (!kv.second.IsMap()) origin.Fail(name, kv.second, "is a section and must be a mapping");
      Walk(kv.second, name, origin, visit);
    } else {
      origin.Throw(name, kv.first,
                   "unknown key '" + name + "' (see `match --help` for the fields)");
    }
  }
}

std::string Absolute(const fs::path& base, const std::string& p) {
  if (p.empty()) return p;
  const fs::path path = fs::path(p).is_absolute() ? fs::path(p) : base / p;
  return fs::absolute(path).lexically_normal().string();
}

// The shortest text that reads back as the same number (1e-09, not 1.0000000000000001e-09).
std::string Short(const std::string& text) {
  double v = 0;
  if (!TryParseDouble(text, &v)) return text;
  char buf[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// "(default X)" for the reference, from a default-constructed config.
std::string DefaultText(const Field& f) {
  const YAML::Node n = f.write(MatchConfig());
  if (!n.IsDefined()) return "";
  if (n.IsScalar()) return n.Scalar().empty() ? "" : " (default " + Short(n.Scalar()) + ")";
  if (n.IsMap()) {
    if (n["value"])
      return " (default " + n["kind"].Scalar() + " " + Short(n["value"].Scalar()) + ")";
    return " (default " + n["kind"].Scalar() + " " + Short(n["start"].Scalar()) + " -> " +
           Short(n["end"].Scalar()) + " over " + n["iterations"].Scalar() + " iterations)";
  }
  return "";
}

// Word-wraps `text` into lines of at most `width` characters (counting UTF-8 code points).
std::vector<std::string> Wrap(const std::string& text, size_t width) {
  auto length = [](const std::string& s) {
    size_t n = 0;
    for (const unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  std::vector<std::string> lines(1);
  std::istringstream words(text);
  for (std::string w; words >> w;) {
    if (!lines.back().empty() && length(lines.back()) + 1 + length(w) > width) lines.emplace_back();
    lines.back() += (lines.back().empty() ? "" : " ") + w;
  }
  return lines;
}

// The config in `root`, read from `path` (named in messages); relative paths resolve against
// `base`.
MatchConfig ReadMatchConfig(YAML::Node root, const std::string& path, const fs::path& base,
                            const std::vector<std::string>& overrides) {
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw InputError(path + ": a config file is a mapping of fields (key: value)");
  std::map<std::string, std::string> overridden;
  for (const std::string& o : overrides) overridden[ApplyOverride(root, o)] = o;
  const Origin origin(path, overridden);

  MatchConfig c;
  c.config_path = path;
  Walk(root, "", origin, [&](const Field& f, const YAML::Node& n) { f.read(n, c, origin); });
  if (!c.eta_scheduled) c.eta = Schedule::Constant(c.elastic.eta);
  c.solver.threads = c.threads;

  const SpectralInitOptions& so = c.initial_map.spectral;
  if (so.zoomout_start > so.num_eigs_fmap || so.zoomout_end < so.zoomout_start)
    throw InputError(path +
                     ": initial_map.spectral needs zoomout_start <= fmap_size and zoomout_end >= "
                     "zoomout_start");
  for (size_t l = 0; l < c.multiscale.levels.size(); ++l)
    if (l > 0 && c.multiscale.levels[l] <= c.multiscale.levels[l - 1])
      throw InputError(path + ": multiscale.levels must be increasing vertex counts, each ≥ 4");
  if (c.multiscale.initial_level > static_cast<int>(c.multiscale.levels.size()))
    throw InputError(path + ": multiscale.initial_level must be at most the number of levels (" +
                     std::to_string(c.multiscale.levels.size()) + " = the full meshes)");
  if (!c.multiscale.iterations.empty() &&
      c.multiscale.iterations.size() != c.multiscale.levels.size() + 1)
    throw InputError(path +
                     ": multiscale.iterations needs one entry per level, the full meshes last (" +
                     std::to_string(c.multiscale.levels.size() + 1) + " entries)");
  if (c.final_projection_curvature_scale != 1.0 && !c.final_projection)
    throw InputError(path +
                     ": iterations.final_projection_curvature_scale acts on the final read-out "
                     "only: it needs iterations.final_projection: true");
  try {
    c.elastic.Check();
  } catch (const InputError& e) {
    throw InputError(path + ": energy: " + e.what());
  }

  // Paths in the file are relative to the file's directory; kept absolute, so that a saved
  // config.yaml reruns from anywhere.
  for (std::string* p : PathFields(c)) *p = Absolute(base, *p);
  if (c.source.empty()) throw InputError(path + ": 'source' (the source mesh) is required");
  if (c.target.empty()) throw InputError(path + ": 'target' (the target mesh) is required");
  if (c.output_directory.empty()) c.output_directory = "out/" + fs::path(path).stem().string();
  c.output_directory = Absolute(fs::current_path(), c.output_directory);
  if ((c.initial_map.method == "map_file" || c.initial_map.method == "vertex_map") &&
      c.initial_map.file.empty())
    throw InputError(path + ": initial_map.method '" + c.initial_map.method +
                     "' needs initial_map.file");
  return c;
}

}  // namespace

namespace {

// yaml-cpp's own conversion errors are the config's errors too.
MatchConfig ReadMatchConfigChecked(YAML::Node root, const std::string& path, const fs::path& base,
                                   const std::vector<std::string>& overrides) {
  try {
    return ReadMatchConfig(root, path, base, overrides);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

}  // namespace

MatchConfig LoadMatchConfig(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": is a directory, not a config file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open config file");
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  return ReadMatchConfigChecked(root, path, fs::path(path).parent_path(), overrides);
}

MatchConfig LoadMatchConfigFromText(const std::string& yaml, const std::string& name,
                                    const std::string& base_directory,
                                    const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::ParserException& e) {
    throw InputError(name + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  return ReadMatchConfigChecked(root, name, base_directory, overrides);
}

std::vector<std::pair<std::string, std::string>> ConfigInputFiles(const MatchConfig& c) {
  MatchConfig& m = const_cast<MatchConfig&>(c);
  std::vector<std::pair<std::string, std::string>> files;
  const std::vector<std::string*> paths = PathFields(m);
  for (size_t k = 0; k < paths.size(); ++k) files.emplace_back(kPathKeys[k], *paths[k]);
  return files;
}

std::string ConfigToYaml(const MatchConfig& c) {
  YAML::Node root(YAML::NodeType::Map);
  for (const Field& f : Fields()) {
    const YAML::Node value = f.write(c);
    if (!value.IsDefined()) continue;
    const std::vector<std::string> keys = SplitKey(f.key);
    std::vector<YAML::Node> chain{root};
    for (size_t i = 0; i + 1 < keys.size(); ++i) {
      if (!chain.back()[keys[i]]) chain.back()[keys[i]] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(chain.back()[keys[i]]);
    }
    chain.back()[keys.back()] = value;
  }
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return std::string(out.c_str()) + "\n";
}

std::string ConfigReference() {
  std::string out =
      "Configuration fields (YAML; every field optional except source and target; paths are\n"
      "relative to the config file; unknown or repeated keys are errors; numbers are range "
      "checked):\n";
  constexpr size_t kKeyColumn = 30, kWidth = 100;
  for (const Field& f : Fields()) {
    std::string line = "  " + f.key;
    const std::vector<std::string> doc = Wrap(f.doc + DefaultText(f), kWidth - kKeyColumn);
    if (line.size() + 2 > kKeyColumn) {
      out += line + "\n";
      line.clear();
    }
    for (const std::string& d : doc) {
      line.resize(kKeyColumn, ' ');
      out += line + d + "\n";
      line.clear();
    }
  }
  out +=
      "Each schedule is {kind: constant, value: V} or {kind: linear|geometric, start: A, end: B,\n"
      "iterations: N, from: K}: A until outer iteration K (0-based; default 0), B from K + N - 1\n"
      "on. The saved config.yaml of a run has every field, with absolute paths.\n";
  return out;
}

}  // namespace libmatch
