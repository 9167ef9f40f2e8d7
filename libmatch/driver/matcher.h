// The alternating optimisation of paper Algorithm 1 (DESIGN §5).
//
// Given the source X and target X̃ (already in working units — unit area unless partial matching)
// and initial maps P (source → target) and Q (target → source):
//   Y ← P X̃,  Ỹ ← Q X
//   repeat (at most K times, until the energy stops decreasing):
//     P ← argmin_P E   (projection of (√β Y, √γ X) onto (√β X̃, √γ Ỹ))
//     Y ← argmin_Y E   (deformation step)
//     Q ← argmin_Q E   (bijective model only)
//     Ỹ ← argmin_Ỹ E   (bijective model only)
// with β, γ, η following their schedules.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "libmatch/driver/projection_guard.h"
#include "libmatch/driver/schedule.h"
#include "libmatch/energy/deformation_step.h"
#include "libmatch/energy/elastic_params.h"
#include "libmatch/eval/curvature.h"
#include "libmatch/eval/map_diagnostics.h"
#include "libmatch/mesh/reorder.h"
#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

class DeformationSolver;
class Projector;

enum class MatchModel { kInjective /* paper eq. 4 */, kBijective /* eq. 6 */ };

// LM settings that replace the solver's from outer iteration `from` on (0-based; -1: never): e.g.
// exact steps for a late stage in which a larger bending weight (a delayed η schedule) must move
// the map along the target.
struct SolverStage {
  int from = -1;
  StepSolverOptions::LinearSolver linear_solver = StepSolverOptions::LinearSolver::kSparseCholesky;
  int lm_max_iterations = 3;
  int max_linear_iterations = 10;

  bool Active(int iteration) const { return from >= 0 && iteration >= from; }
  // `base` with this stage's LM settings.
  StepSolverOptions Apply(StepSolverOptions base) const {
    base.linear_solver = linear_solver;
    base.lm_max_iterations = lm_max_iterations;
    base.max_linear_iterations = max_linear_iterations;
    return base;
  }
};

// The algorithm's settings (no files, outputs or reporting: those are the app's MatchConfig,
// driver/config.h, converted by ToMatcherOptions in match_pipeline.h).
struct MatcherOptions {
  MatchModel model = MatchModel::kBijective;
  // Meshes are at unit area (paper §5.2). false: partial matching — α is divided by the source
  // area and β, γ by the product of both areas (paper §6.2).
  bool unit_area = true;
  ElasticParams elastic;  // α, μ, λ, ε, the bending model; η comes from `eta`
  Schedule beta = Schedule::Linear(1e3, 2e5, 200);
  Schedule gamma = Schedule::Constant(2e4);  // reversibility weight (bijective model)
  Schedule eta = Schedule::Constant(0.01);   // bending weight
  int max_iterations = 300;
  // Stop when the relative decrease of the total energy stays below this for `patience`
  // consecutive outer iterations once every schedule has reached its final value.
  double relative_tolerance = 1e-5;
  int patience = 3;
  int max_failed_steps = 5;        // consecutive rejected iterations before SolveError
  StepSolverOptions solver;        // path (L-BFGS / LM), linear solver, iteration caps, threads
  SolverStage solver_final_stage;  // other LM settings from some iteration on (off by default)
  int threads = 0;                 // projections; 0 = all cores
  // Map diagnostics (curvature error, flips, area distortion) every this many iterations and at
  // the last one; 0 = never.
  int diagnostics_interval = 5;
  // Weight of the soft landmark anchors (SetLandmarkAnchors); 0 = off. Scaled like β.
  double landmark_weight = 0;
  // Work on spatially renumbered copies of both meshes (MeshReordering::Spatial, for cache
  // locality of the deformation steps); everything the matcher takes and gives (maps, Y, Ỹ,
  // landmarks, MatchState) stays in the callers' numbering. false: work on the meshes as given.
  bool reorder_meshes = true;
  // Fold guard (driver/fold_guard.h): shorten each deformation step locally where it would fold a
  // triangle or shrink it below elastic.fold_margin (away from existing folds).
  bool fold_guard = false;
  // Projection guard (driver/projection_guard.h): after each P- and Q-step and in ProjectFinal,
  // when the new map has more flipped, or more flipped or degenerate, mapped triangles than the
  // initial map (Initialize's; Restore's without it), reset the rows of the corners of the
  // triangles whose orientation state got worse (ok < degenerate < flipped) to the previous map:
  // P and Q never fold more than the initial maps.
  bool projection_guard = false;
  // With the projection guard: pull a row it resets halfway back (the step's own projection of the
  // midpoint, projection_guard.h) up to this many times before resetting it; 0 = reset at once.
  int projection_guard_halvings = 0;
  // Curvature feature channel (beyond the paper; 0 = off): the P-step also matches the signed
  // mean curvature, minimising per row β|b·X̃_t − y_i|² + γ|b·Ỹ_t − x_i|² + w·β|b·H̃_t − H_i|²
  // (the Q-step alike with the roles swapped), H, H̃ computed once per run on the working meshes
  // (unit area: dimensionless up to √area) with curvature_feature_estimator. κ = w·β keeps the
  // channel's weight relative to the mismatch along the β schedule. The term, summed with the
  // source's (target's) lumped mass, is part of the total energy (IterationRecord::feature).
  double curvature_feature_weight = 0;
  CurvatureEstimator curvature_feature_estimator = CurvatureEstimator::kCotangent;
  // Each mesh's H is clamped to ± this quantile of its |H| (in (0, 1]; 1: unclamped): the
  // squared term would otherwise let the few extreme values of creases and slivers (cotangent H
  // on SHREC'07) pull their rows anywhere on the other mesh.
  double curvature_feature_quantile = 0.99;
  // Then this many rounds of 1-ring averaging (H_i ← mean of H_i and its neighbours; 0: none):
  // per-vertex H is noisy, and a noisy feature pins rows to the noise.
  int curvature_feature_smoothing = 0;
  // From outer iteration curvature_feature_late_from on (0-based; -1: never) the features use
  // curvature_feature_late_smoothing rounds instead (≥ 0): a coarse-to-fine feature, smooth while
  // the map travels, sharper once it has settled near the features it should align.
  int curvature_feature_late_from = -1;
  int curvature_feature_late_smoothing = 0;
  // κ = w·β(0) throughout instead of w·β: the channel's relative weight fades as β ramps up
  // (strong while the deformed meshes are far from the other surface, weak for the final map).
  bool curvature_feature_fade = false;
  // Curvature alignment in the deformation steps (beyond the paper; 0 = off): the Y-step also
  // minimises κ m_i (H̃(a_i) + g_i·(y_i − a_i) − H_i)² per vertex, κ = w·β, a_i = (PX̃)_i, g_i the
  // gradient of H̃ on the face of a_i — the linear model of the other mesh's feature H̃ at the
  // anchor — as a 1-D anchor along g_i whose slide is clamped to ± curvature_alignment_radius ×
  // the other mesh's mean edge length (curvature_alignment.h; the Ỹ-step alike). The features are
  // those of the channel above (estimator, quantile, smoothing), which may be off (weight 0). The
  // deformed meshes, not only the projection, then carry the curvature alignment.
  double curvature_alignment_weight = 0;
  double curvature_alignment_radius = 2;  // > 0, in mean edge lengths of the other mesh
  // The channel's weight in ProjectFinal, as a multiple of its weight κ in the P- and Q-steps
  // (≥ 0, finite; 1: the same weights; 0: the plain 6-D projection of the final deformed meshes).
  // The channel pulls rows towards curvature-matching points that the smooth deformed meshes only
  // partly follow: a read-out with less of it is smoother (area distortion, flips) but gives back
  // part of the curvature alignment (docs/nonisometric.md, "Reading the map out of the deformed
  // meshes").
  double final_projection_curvature_scale = 1;
};

// Everything that determines the rest of a run: saving and restoring it resumes exactly.
struct MatchState {
  int iteration = 0;       // outer iterations completed
  Vertices Y;              // #V×3 deformed source
  Vertices Ytilde;         // #Ṽ×3 deformed target (bijective model; empty for injective)
  SurfaceMap P;            // #V rows on target faces
  SurfaceMap Q;            // #Ṽ rows on source faces (bijective model)
  double last_energy = 0;  // total energy after the last completed iteration (0 before the first)
  int small_decrease_streak = 0;
  int failed_step_streak = 0;
  // LM trust-region radii at the end of the last Y- and Ỹ-steps (0: not yet solved). Each step
  // starts from its previous radius: with a budget of 2–3 LM iterations, a fresh, too large radius
  // can spend the whole budget on rejected trial steps and leave Y unchanged.
  double radius_forward = 0, radius_backward = 0;
};

struct IterationRecord {
  int iteration = 0;  // 1-based
  double beta = 0, gamma = 0, eta = 0;
  StepEnergies forward;  // Y-step terms: W_def(X,Y), β‖PX̃−Y‖², γ‖QY−X̃‖²
  StepEnergies backward;  // Ỹ-step terms: W_def(X̃,Ỹ), β‖QX−Ỹ‖², γ‖PỸ−X‖² (bijective)
  double feature = 0;  // w·β(‖PH̃ − H‖²_X + ‖QH − H̃‖²_X̃): the curvature feature channel
  double total = 0;  // E_inj or E_bij after the iteration (+ feature)
  double seconds_p = 0, seconds_y = 0, seconds_q = 0, seconds_ytilde = 0;
  int p_changed = 0, q_changed = 0;  // rows whose face changed in the projection (guarded)
  int y_solver_iterations = 0, ytilde_solver_iterations = 0;
  int y_held_back = 0, ytilde_held_back = 0;  // vertices whose step the fold guard shortened
  int p_held_back = 0, q_held_back = 0;  // rows of P, Q the projection guard reset or pulled back
  bool rejected = false;                 // a deformation step failed; its previous value was kept
  std::string message;                   // the failure message when rejected
  // Curvature error, flips and area distortion of P (and Q) after this iteration: every
  // options.diagnostics_interval iterations and at the last one (absent otherwise).
  std::optional<MapDiagnostics> diagnostics, diagnostics_reverse;
};

class Matcher {
 public:
  // source, target: meshes in working units (they must outlive the matcher). Every vertex and
  // face id going in or out is in their numbering (see MatcherOptions::reorder_meshes).
  Matcher(const TriangleMesh& source, const TriangleMesh& target, const MatcherOptions& options);
  ~Matcher();

  // Y ← P X̃, Ỹ ← Q X (Q ignored for the injective model).
  void Initialize(const SurfaceMap& P, const SurfaceMap& Q);
  // Continue from a saved state (same meshes and config).
  void Restore(const MatchState& state);
  // Soft landmark anchors (options.landmark_weight > 0): (source vertex, target vertex) pairs; the
  // Y-step pulls y_s towards x̃_t, the Ỹ-step ỹ_t towards x_s.
  void SetLandmarkAnchors(const std::vector<std::pair<int, int>>& pairs);

  // One outer iteration; throws SolveError after options.max_failed_steps consecutive rejections.
  IterationRecord Iterate();
  // True when the stopping rule (relative decrease, patience, schedules finished) or K is met.
  bool Done() const;
  std::string StopReason() const;

  // Runs until Done(); calls on_iteration after each iteration (progress, logs, checkpoints).
  void Run(const std::function<void(const IterationRecord&, const MatchState&)>& on_iteration = {});

  // The map read-out after the last iteration (config.final_projection): the P- and Q-steps once
  // more, from the final Y and Ỹ with the last weights, the curvature feature channel's scaled by
  // options.final_projection_curvature_scale, and with the projection guard when it is on
  // (without ProjectFinal, P and Q are those of the last iteration's projection steps, taken
  // before its deformation steps).
  struct FinalProjectionReport {
    int p_changed = 0, q_changed = 0;      // rows whose face differs from the last P-, Q-step
    int p_held_back = 0, q_held_back = 0;  // rows the projection guard reset (or pulled back)
  };
  FinalProjectionReport ProjectFinal();

  const MatchState& state() const { return published_; }
  // Energies of the current state with the weights of iteration `iteration`, without solving.
  IterationRecord EvaluateCurrent() const;

  // Test seam: called with the report of every deformation step before the matcher acts on it;
  // setting report->success = false makes the step count as failed (its Y is then restored).
  void SetStepObserver(std::function<void(StepReport*)> observer);

  // Wall-clock seconds spent computing the curvature feature's H and H̃ (0 when it is off).
  double curvature_feature_seconds() const { return feature_seconds_; }

 private:
  bool bijective() const { return options_.model == MatchModel::kBijective; }
  IterationRecord Weights(int iteration) const;  // β, γ, η of 0-based `iteration`
  DeformationStep ForwardStep(const IterationRecord& weights) const;
  DeformationStep BackwardStep(const IterationRecord& weights) const;
  void EvaluateInto(IterationRecord* rec) const;  // rec->forward/backward/total at the state
  // P-step with the channel's κ times feature_scale; returns the rows whose face changed,
  // *held_back the rows the projection guard reset.
  int ProjectP(double beta, double gamma, double feature_scale, int* held_back);
  int ProjectQ(double beta, double gamma, double feature_scale,
               int* held_back);  // Q-step (bijective model)
  bool SolveInto(DeformationSolver& solver, const DeformationStep& step, Vertices* Y,
                 double* radius, int* iterations, int* held_back, double* seconds,
                 std::string* message);
  void Publish();            // published_ ← state_ in the callers' numbering
  void SetFlipAllowances();  // the projection guard's, from state_.P and state_.Q

  // From here on, vertex and face ids are those of source_ and target_: the renumbered meshes
  // (options.reorder_meshes) or the callers' own.
  MeshReordering source_order_, target_order_;
  TriangleMesh source_reordered_, target_reordered_;  // empty unless options.reorder_meshes
  const TriangleMesh& source_;
  const TriangleMesh& target_;
  MatcherOptions options_;
  double alpha_scale_source_ = 1, alpha_scale_target_ = 1, weight_scale_ = 1;  // partial matching
  std::unique_ptr<Projector> onto_target_;       // faces of X̃, primary X̃, secondary Ỹ
  std::unique_ptr<Projector> onto_source_;       // faces of X, primary X, secondary Y
  std::unique_ptr<DeformationSolver> forward_;   // Y-steps (rest X)
  std::unique_ptr<DeformationSolver> backward_;  // Ỹ-steps (rest X̃), bijective model
  std::unique_ptr<MapDiagnosticsEvaluator> diagnose_p_, diagnose_q_;  // when diagnostics are on
  std::vector<std::pair<int, int>> landmarks_;  // soft anchors (source vertex, target vertex)
  // The curvature features of source_ and target_ (empty unless the channel or the alignment is
  // on); with the alignment, their per-face gradients (FeatureGradients) and the clamp radius ρ of
  // a step whose other mesh is the source (target).
  Eigen::VectorXd feature_source_, feature_target_;
  Eigen::MatrixX3d feature_gradients_source_, feature_gradients_target_;
  double alignment_radius_source_ = 0, alignment_radius_target_ = 0;
  double feature_seconds_ = 0;
  int feature_smoothing_ = -1;  // the rounds of the features in use (-1: not yet computed)
  int FeatureSmoothing(int iteration) const;  // the rounds of 0-based `iteration`
  // Recomputes the features (and gradients, the projectors' channel) when `iteration` needs
  // other rounds than those in use.
  void UpdateFeatures(int iteration);
  double FeatureEnergy(double beta) const;  // IterationRecord::feature at the state
  double FeatureKappa(double beta) const;   // the channel's weight κ at mismatch weight β
  MatchState state_;                        // numbered as source_, target_
  MatchState published_;                    // state_ numbered as the callers' meshes
  std::function<void(StepReport*)> step_observer_;
  std::unique_ptr<ProjectionGuard> guard_p_,
      guard_q_;  // options.projection_guard: P, Q (bijective)
  // The projection guard's allowances: the flipped and bad counts of the maps the run started
  // from (none for a mirrored map).
  FlipAllowance allowed_p_, allowed_q_;
  bool allowances_set_ = false;
};

}  // namespace libmatch
