// The matcher's configuration: every field with a default, read from YAML (yaml-cpp stays inside
// the driver's .cc files). Unknown keys and wrong types are errors naming the key, the file and the
// line.
#pragma once

#include <string>
#include <vector>

#include "libmatch/driver/matcher.h"
#include "libmatch/driver/schedule.h"
#include "libmatch/energy/deformation_step.h"
#include "libmatch/energy/elastic_params.h"
#include "libmatch/eval/ground_truth_files.h"
#include "libmatch/init/hot_zoomout.h"
#include "libmatch/init/protrusion_cones.h"
#include "libmatch/init/spectral_init.h"
#include "libmatch/multiscale/edge_collapse.h"

namespace libmatch {

struct InitialMapConfig {
  // nearest:    closest points of the unit-area source on the unit-area target (after `align`);
  // map_file:   P from `file` (and Q from `reverse_file`, or nearest-point when absent);
  // vertex_map: P from a vertex-to-vertex `file` (`one_based` for MATLAB-style ids);
  // spectral:   functional map + ZoomOut from landmarks (libmatch/init/spectral_init.h);
  // orbifold:   orbifold Tutte embeddings with 3 or 4 landmark cones (genus-0 closed meshes).
  // hot:        hyperbolic orbifold Tutte embeddings, every landmark a cone (n >= 3; genus-0
  // closed). hot_or_spectral: hot and spectral, keeping the pair of maps with the smaller
  // round-trip error. hot_zoomout: hot refined by ZoomOut (spectral.zoomout_* schedule).
  std::string method = "nearest";
  std::string file, reverse_file;
  bool one_based = false;
  std::string align = "none";     // none | icp | landmarks | landmarks+icp (before nearest-point)
  bool allow_reflection = false;  // may the rigid alignment mirror the source?
  std::string orbifold = "442";   // orbifold type: 442 (3 cones) | 2222 (4 cones)
  // Landmarks: a pairs file, or two .vts files whose line k correspond.
  std::string landmarks, source_landmarks, target_landmarks;
  std::vector<int> landmark_lines;  // 0-based lines of the .vts files to use (empty: all)
  // Sizes of the spectral initializer's functional map and ZoomOut (initial_map.spectral.*).
  SpectralInitOptions spectral;
  // Landmark guidance of ZoomOut: none | moderate | strong (DefaultGuidanceCandidates) | select
  // (all three, keeping the maps with the smallest round-trip error ‖QPX̃−X̃‖ + ‖PQX−X‖ among
  // those not mirrored: ChooseMapPair, init/map_pair_choice.h).
  std::string landmark_guidance = "none";
  // hot: extra cones at matched protrusion tips far from the landmarks (initial_map.hot.*).
  ProtrusionConeOptions protrusion_cones;
  // hot_zoomout: weight of the anchor to HOT's image in ZoomOut (initial_map.hot.zoomout_anchor).
  HotZoomOutOptions hot_zoomout;
};

// Coarse-to-fine matching (libmatch/multiscale): match on simplified meshes first, then prolong.
struct MultiscaleConfig {
  std::vector<int>
      levels;  // vertex counts of the coarser levels, coarsest first (empty: one level)
  std::vector<int>
      iterations;  // outer iterations per level, full meshes last (empty: 40, then 10 each)
  // The level the built-in initializers run on (0 = coarsest, levels.size() = the full meshes;
  // -1 = the finest level with at most kInitialLevelVertices vertices on both sides, else the
  // coarsest); their maps are restricted to the coarsest level and prolonged to the full meshes.
  int initial_level = -1;
  static constexpr int kInitialLevelVertices = 10000;
  // Which edges the simplification collapses first (quadric error keeps hands and feet; edge
  // length is the order before, BENCHMARKS.md "Multiscale").
  CollapseCost simplification = CollapseCost::kQuadric;
  // Soft landmark anchors on the coarser levels (weight as energy.landmark_weight, which acts on
  // the full meshes): they keep the coarse match from sliding off the landmarks.
  double landmark_weight = 100.0;
};

struct MatchConfig {
  std::string config_path;     // the file this was read from ("" for defaults)
  std::string source, target;  // mesh paths (resolved against the config file's directory)
  MatchModel model = MatchModel::kBijective;
  // Scale both meshes to unit area (paper §5.2). false: partial matching — no scaling, α is divided
  // by s = source area and β, γ by s·s̃ (paper §6.2).
  bool unit_area = true;
  InitialMapConfig initial_map;
  ElasticParams elastic;
  // Soft landmark anchors during refinement (energy.landmark_weight; 0 = off): the configured
  // initial_map landmarks pull the deformed meshes, weight · Σ_k |y_{s_k} − x̃_{t_k}|² (working
  // units).
  double landmark_weight = 0.0;
  // Curvature feature channel in the projection (energy.curvature_feature_weight, 0 = off;
  // MatcherOptions::curvature_feature_weight) and its mean-curvature estimator.
  double curvature_feature_weight = 0.0;
  CurvatureEstimator curvature_feature_estimator = CurvatureEstimator::kCotangent;
  double curvature_feature_quantile = 0.99;
  int curvature_feature_smoothing = 0;
  int curvature_feature_late_from = -1;  // MatcherOptions::curvature_feature_late_from
  int curvature_feature_late_smoothing = 0;
  bool curvature_feature_fade = false;
  // Curvature alignment in the deformation steps (energy.curvature_alignment_weight, 0 = off;
  // MatcherOptions::curvature_alignment_weight) and its clamp radius in mean edge lengths.
  double curvature_alignment_weight = 0.0;
  double curvature_alignment_radius = 2.0;
  Schedule beta = Schedule::Linear(1e3, 2e5, 200);
  Schedule gamma = Schedule::Constant(2e4);  // reversibility weight (bijective model)
  Schedule eta;                              // bending weight; default: constant elastic.eta
  bool eta_scheduled = false;
  int max_iterations = 300;
  // Stop when the relative decrease of the total energy stays below this for `patience`
  // consecutive outer iterations once every schedule has reached its final value.
  double relative_tolerance = 1e-5;
  int patience = 3;
  // Read P and Q out by projecting the final Y, Ỹ once more (Matcher::ProjectFinal) instead of
  // keeping those of the last iteration's projection steps.
  bool final_projection = false;
  // The curvature feature channel's weight in that read-out, times its weight in the iterations
  // (MatcherOptions::final_projection_curvature_scale; only with final_projection).
  double final_projection_curvature_scale = 1.0;
  // Rounds of the local fold repair of the finished maps (driver/fold_repair.h); 0 = off.
  int fold_repair_rounds = 0;
  bool fold_guard = false;        // MatcherOptions::fold_guard (driver/fold_guard.h)
  bool projection_guard = false;  // MatcherOptions::projection_guard (driver/projection_guard.h)
  int projection_guard_halvings = 0;  // MatcherOptions::projection_guard_halvings
  int max_failed_steps = 5;  // consecutive rejected steps before the run is declared failed
  StepSolverOptions solver;
  // LM settings from outer iteration solver_final_stage.from on (-1: never).
  SolverStage solver_final_stage;
  // Solve on spatially renumbered meshes (MatcherOptions::reorder_meshes); outputs are in the
  // input numbering either way.
  bool reorder_meshes = true;
  int threads = 0;               // 0 = all cores; used by projection and solver evaluation
  std::string output_directory;  // default: out/<config file stem>
  int checkpoint_interval = 25;  // outer iterations between checkpoints (0 = never)
  int diagnostics_interval = 5;  // outer iterations between map diagnostics in the log (0 = never)
  bool write_panel = true;
  bool progress = true;
  GroundTruthFiles ground_truth;  // evaluated at the end of a run (eval/ground_truth_files.h)
  MultiscaleConfig multiscale;
};

// Reads `path`, applies `overrides` ("key.path=value", YAML scalars or flow sequences), resolves
// relative mesh and map paths against the directory of `path`, and checks every field.
MatchConfig LoadMatchConfig(const std::string& path,
                            const std::vector<std::string>& overrides = {});

// The same from YAML text in memory (e.g. the Python module's dicts): `name` stands for the file
// in messages and config_path, and relative paths resolve against `base_directory`.
MatchConfig LoadMatchConfigFromText(const std::string& yaml, const std::string& name,
                                    const std::string& base_directory,
                                    const std::vector<std::string>& overrides = {});

// Every field (defaults filled in) as YAML, readable by LoadMatchConfig.
std::string ConfigToYaml(const MatchConfig& config);

// Documentation of every field, for `match --help` and the README.
std::string ConfigReference();

}  // namespace libmatch
