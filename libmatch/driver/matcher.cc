#include "libmatch/driver/matcher.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "libmatch/driver/fold_guard.h"
#include "libmatch/driver/projection_guard.h"
#include "libmatch/energy/deformation_solver.h"
#include "libmatch/eval/curvature_feature.h"
#include "libmatch/projection/projector.h"
#include "libmatch/util/error.h"

namespace libmatch {
namespace {

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

Matcher::Matcher(const TriangleMesh& source, const TriangleMesh& target,
                 const MatcherOptions& options)
    : source_order_(options.reorder_meshes ? MeshReordering::Spatial(source)
                                           : MeshReordering::Identity(source)),
      target_order_(options.reorder_meshes ? MeshReordering::Spatial(target)
                                           : MeshReordering::Identity(target)),
      source_reordered_(options.reorder_meshes ? source_order_.Apply(source) : TriangleMesh()),
      target_reordered_(options.reorder_meshes ? target_order_.Apply(target) : TriangleMesh()),
      source_(options.reorder_meshes ? source_reordered_ : source),
      target_(options.reorder_meshes ? target_reordered_ : target),
      options_(options) {
  if (!options_.unit_area) {
    // Partial matching (paper §6.2): no rescaling, so the weights absorb the areas instead.
    alpha_scale_source_ = 1.0 / source_.total_area();
    alpha_scale_target_ = 1.0 / target_.total_area();
    weight_scale_ = 1.0 / (source_.total_area() * target_.total_area());
  }
  if (!std::isfinite(options_.curvature_feature_weight) || options_.curvature_feature_weight < 0)
    throw InputError("curvature feature weight must be finite and >= 0");
  if (!(options_.curvature_feature_quantile > 0 && options_.curvature_feature_quantile <= 1))
    throw InputError("curvature feature quantile must be in (0, 1]");
  if (options_.curvature_feature_smoothing < 0 || options_.curvature_feature_late_smoothing < 0)
    throw InputError("curvature feature smoothing (and late smoothing) must be >= 0 rounds");
  if (!std::isfinite(options_.final_projection_curvature_scale) ||
      options_.final_projection_curvature_scale < 0)
    throw InputError("final projection curvature scale must be finite and >= 0");
  if (!std::isfinite(options_.curvature_alignment_weight) ||
      options_.curvature_alignment_weight < 0)
    throw InputError("curvature alignment weight must be finite and >= 0");
  if (!std::isfinite(options_.curvature_alignment_radius) ||
      !(options_.curvature_alignment_radius > 0))
    throw InputError("curvature alignment radius must be finite and > 0");
  onto_target_ = std::make_unique<Projector>(target_.F(), target_.V());
  forward_ = std::make_unique<DeformationSolver>(source_);
  if (bijective()) {
    onto_source_ = std::make_unique<Projector>(source_.F(), source_.V());
    backward_ = std::make_unique<DeformationSolver>(target_);
  }
  if (options_.curvature_alignment_weight > 0) {
    alignment_radius_target_ = options_.curvature_alignment_radius * target_.mean_edge_length();
    if (bijective())
      alignment_radius_source_ = options_.curvature_alignment_radius * source_.mean_edge_length();
  }
  UpdateFeatures(0);
  if (options_.projection_guard) {
    guard_p_ = std::make_unique<ProjectionGuard>(source_, target_);
    if (bijective()) guard_q_ = std::make_unique<ProjectionGuard>(target_, source_);
  }
  if (options_.diagnostics_interval > 0) {
    diagnose_p_ = std::make_unique<MapDiagnosticsEvaluator>(source_, target_, !options_.unit_area);
    if (bijective())
      diagnose_q_ =
          std::make_unique<MapDiagnosticsEvaluator>(target_, source_, !options_.unit_area);
  }
}

Matcher::~Matcher() = default;

int Matcher::FeatureSmoothing(int iteration) const {
  const int from = options_.curvature_feature_late_from;
  return from >= 0 && iteration >= from ? options_.curvature_feature_late_smoothing
                                        : options_.curvature_feature_smoothing;
}

void Matcher::UpdateFeatures(int iteration) {
  if (!(options_.curvature_feature_weight > 0 || options_.curvature_alignment_weight > 0)) return;
  const int smoothing = FeatureSmoothing(iteration);
  if (smoothing == feature_smoothing_) return;
  const auto start = std::chrono::steady_clock::now();
  feature_smoothing_ = smoothing;
  feature_source_ = CurvatureFeature(source_, options_.curvature_feature_estimator,
                                     options_.curvature_feature_quantile, smoothing);
  feature_target_ = CurvatureFeature(target_, options_.curvature_feature_estimator,
                                     options_.curvature_feature_quantile, smoothing);
  if (options_.curvature_feature_weight > 0) {
    onto_target_->SetFeature(feature_target_);
    if (bijective()) onto_source_->SetFeature(feature_source_);
  }
  if (options_.curvature_alignment_weight > 0) {
    feature_gradients_target_ = FeatureGradients(target_, feature_target_);
    if (bijective()) feature_gradients_source_ = FeatureGradients(source_, feature_source_);
  }
  feature_seconds_ += Seconds(start);
}

void Matcher::Initialize(const SurfaceMap& P, const SurfaceMap& Q) {
  P.Check(target_.num_faces());
  state_ = MatchState();
  state_.P = MapToReordered(P, source_order_, target_order_);
  state_.Y = state_.P.Apply(target_.V(), target_.F());
  if (bijective()) {
    Q.Check(source_.num_faces());
    state_.Q = MapToReordered(Q, target_order_, source_order_);
    state_.Ytilde = state_.Q.Apply(source_.V(), source_.F());
  }
  SetFlipAllowances();
  Publish();
}

void Matcher::SetFlipAllowances() {
  if (!options_.projection_guard) return;
  allowed_p_ = InitialFlipAllowance(source_, target_, state_.P);
  if (bijective()) allowed_q_ = InitialFlipAllowance(target_, source_, state_.Q);
  allowances_set_ = true;
}

void Matcher::Restore(const MatchState& state) {
  if (state.Y.rows() != source_.num_vertices() || state.P.size() != source_.num_vertices() ||
      (bijective() &&
       (state.Ytilde.rows() != target_.num_vertices() || state.Q.size() != target_.num_vertices())))
    throw InputError("checkpoint does not match the meshes of this run");
  state_ = state;
  state_.Y = source_order_.RowsToReordered(state.Y);
  state_.P = MapToReordered(state.P, source_order_, target_order_);
  if (bijective()) {
    state_.Ytilde = target_order_.RowsToReordered(state.Ytilde);
    state_.Q = MapToReordered(state.Q, target_order_, source_order_);
  }
  // After Initialize (a resumed run) the initial maps' allowances stay; otherwise (a multiscale
  // level after the first) the map the level starts from gives them.
  if (!allowances_set_) SetFlipAllowances();
  UpdateFeatures(state_.iteration);
  Publish();
}

void Matcher::Publish() {
  const MatchState& s = state_;
  published_ = s;
  published_.Y = source_order_.RowsToOriginal(s.Y);
  published_.P = MapToOriginal(s.P, source_order_, target_order_);
  if (bijective()) {
    published_.Ytilde = target_order_.RowsToOriginal(s.Ytilde);
    published_.Q = MapToOriginal(s.Q, target_order_, source_order_);
  }
}

void Matcher::SetLandmarkAnchors(const std::vector<std::pair<int, int>>& pairs) {
  landmarks_.clear();
  for (const auto& [s, t] : pairs) {
    if (s < 0 || s >= source_.num_vertices() || t < 0 || t >= target_.num_vertices())
      throw InputError("landmark anchor (" + std::to_string(s) + ", " + std::to_string(t) +
                       ") is outside the meshes");
    landmarks_.emplace_back(source_order_.ReorderedVertex(s), target_order_.ReorderedVertex(t));
  }
}

// The curvature alignment of a deformation step (MatcherOptions::curvature_alignment_weight):
// weight κ (0: off), the rest mesh's feature H, the other mesh's H̃, its per-face gradients and the
// clamp radius ρ of the slides.
struct AlignmentInputs {
  double weight = 0;
  const Eigen::VectorXd* own = nullptr;
  const Eigen::VectorXd* others = nullptr;
  const Eigen::MatrixX3d* gradients = nullptr;
  double radius = 0;
};

// One deformation step of Algorithm 1 on `rest`, the other mesh being `other`: anchors =
// map·X_other (P X̃ for the Y-step, Q X for the Ỹ-step), the reverse term reverse_map·Y ≈ X_other,
// the optional fold penalty and fold guard (normals of `other` where map sends each triangle),
// landmark anchors (landmarks: (vertex of rest, vertex of other) pairs) and curvature alignment:
// per vertex i, g_i = the gradient of H̃ on the face of a_i, s_i = clamp(−(H̃(a_i) − H_i)/|g_i|,
// −ρ, ρ).
static DeformationStep MakeStep(const TriangleMesh& rest, const TriangleMesh& other,
                                const SurfaceMap& map, const SurfaceMap* reverse_map,
                                const ElasticParams& elastic, double alpha_scale, double beta,
                                double gamma, double eta,
                                const std::vector<std::pair<int, int>>& landmarks,
                                double landmark_weight, bool fold_guard,
                                const AlignmentInputs& alignment) {
  DeformationStep step;
  step.rest = &rest;
  step.elastic = elastic;
  step.elastic.alpha *= alpha_scale;
  step.elastic.eta = eta;
  step.beta = beta;
  step.anchors = map.Apply(other.V(), other.F());
  if (elastic.mismatch_tangential < 1.0)  // the other surface's normals where the anchors lie
    step.anchor_normals = map.Apply(Eigen::MatrixXd(VertexNormals(other.V(), other.F())), other.F())
                              .rowwise()
                              .normalized();
  if (reverse_map) {
    step.gamma = gamma;
    step.reverse_map = reverse_map;
    step.reverse_targets = other.V();
    step.reverse_mass = other.vertex_mass();
  }
  // The fold penalty's and the fold guard's reference (fold_guard.h; a mirrored map's are turned
  // over, SHREC'07 plier 201 -> 203, BENCHMARKS.md "Non-isometric pairs").
  if (elastic.fold_weight > 0.0 || fold_guard)
    step.fold_normals = FoldReferenceNormals(rest, other, map);
  if (landmark_weight > 0.0 && !landmarks.empty()) {
    step.landmark_weight = landmark_weight;
    step.landmark_positions.resize(static_cast<int>(landmarks.size()), 3);
    for (size_t k = 0; k < landmarks.size(); ++k) {
      step.landmark_vertices.push_back(landmarks[k].first);
      step.landmark_positions.row(static_cast<int>(k)) = other.V().row(landmarks[k].second);
    }
  }
  if (alignment.weight > 0.0) {
    const int n = rest.num_vertices();
    step.curvature_alignment_weight = alignment.weight;
    step.curvature_gradients.resize(n, 3);
    step.curvature_slides.resize(n);
    const Eigen::VectorXd pulled = map.Apply(Eigen::MatrixXd(*alignment.others), other.F()).col(0);
    for (int i = 0; i < n; ++i) {
      const Eigen::RowVector3d g = alignment.gradients->row(map[i].face);
      const double norm = g.norm();
      step.curvature_gradients.row(i) = g;
      step.curvature_slides(i) = norm > 0.0 ? std::clamp(-(pulled(i) - (*alignment.own)(i)) / norm,
                                                         -alignment.radius, alignment.radius)
                                            : 0.0;
    }
  }
  return step;
}

IterationRecord Matcher::Weights(int iteration) const {
  IterationRecord rec;
  rec.beta = options_.beta(iteration) * weight_scale_;
  rec.gamma = bijective() ? options_.gamma(iteration) * weight_scale_ : 0.0;
  rec.eta = options_.eta(iteration);
  return rec;
}

DeformationStep Matcher::ForwardStep(const IterationRecord& w) const {
  const AlignmentInputs alignment{options_.curvature_alignment_weight * w.beta, &feature_source_,
                                  &feature_target_, &feature_gradients_target_,
                                  alignment_radius_target_};
  return MakeStep(source_, target_, state_.P, bijective() ? &state_.Q : nullptr, options_.elastic,
                  alpha_scale_source_, w.beta, w.gamma, w.eta, landmarks_,
                  options_.landmark_weight * weight_scale_, options_.fold_guard, alignment);
}

DeformationStep Matcher::BackwardStep(const IterationRecord& w) const {
  std::vector<std::pair<int, int>> reversed;
  for (const auto& [s, t] : landmarks_) reversed.emplace_back(t, s);
  const AlignmentInputs alignment{options_.curvature_alignment_weight * w.beta, &feature_target_,
                                  &feature_source_, &feature_gradients_source_,
                                  alignment_radius_source_};
  return MakeStep(target_, source_, state_.Q, &state_.P, options_.elastic, alpha_scale_target_,
                  w.beta, w.gamma, w.eta, reversed, options_.landmark_weight * weight_scale_,
                  options_.fold_guard, alignment);
}

void Matcher::EvaluateInto(IterationRecord* rec) const {
  rec->forward = forward_->Evaluate(ForwardStep(*rec), state_.Y);
  rec->total = rec->forward.total;
  if (bijective()) {
    rec->backward = backward_->Evaluate(BackwardStep(*rec), state_.Ytilde);
    rec->total += rec->backward.total;
  }
  if (options_.curvature_feature_weight > 0) {
    rec->feature = FeatureEnergy(rec->beta);
    rec->total += rec->feature;
  }
}

// κ: w·β, or with curvature_feature_fade w·β(0), constant while β ramps up.
double Matcher::FeatureKappa(double beta) const {
  const double w = options_.curvature_feature_weight;
  return options_.curvature_feature_fade ? w * options_.beta(0) * weight_scale_ : w * beta;
}

// w·β Σ_i m_i ((P H̃)_i − H_i)² (+ the Q side): the channel's part of the energy the P- and
// Q-steps minimise.
double Matcher::FeatureEnergy(double beta) const {
  const auto mismatch = [](const SurfaceMap& map, const TriangleMesh& rest,
                           const Eigen::VectorXd& own, const TriangleMesh& other,
                           const Eigen::VectorXd& others) {
    const Eigen::VectorXd pulled = map.Apply(Eigen::MatrixXd(others), other.F()).col(0);
    return (rest.vertex_mass().array() * (pulled - own).array().square()).sum();
  };
  double sum = mismatch(state_.P, source_, feature_source_, target_, feature_target_);
  if (bijective()) sum += mismatch(state_.Q, target_, feature_target_, source_, feature_source_);
  return FeatureKappa(beta) * sum;
}

bool Matcher::SolveInto(DeformationSolver& solver, const DeformationStep& step, Vertices* Y,
                        double* radius, int* iterations, int* held_back, double* seconds,
                        std::string* message) {
  const auto start = std::chrono::steady_clock::now();
  const SolverStage& stage = options_.solver_final_stage;
  StepSolverOptions options =
      stage.Active(state_.iteration) ? stage.Apply(options_.solver) : options_.solver;
  if (*radius > 0) options.initial_trust_region_radius = *radius;
  const Vertices before = step_observer_ || options_.fold_guard ? *Y : Vertices();
  StepReport report = solver.Solve(step, options, Y);  // leaves *Y unchanged on failure
  if (step_observer_) {
    step_observer_(&report);
    if (!report.success) *Y = before;
  }
  if (options_.fold_guard && report.success)
    *held_back = GuardFolds(step.rest->F(), step.rest->face_areas(), step.fold_normals, before, Y,
                            FoldGuardOptions{step.elastic.fold_margin})
                     .vertices_held_back;
  *seconds = Seconds(start);
  *iterations = report.iterations;
  if (report.success && report.trust_region_radius > 0) *radius = report.trust_region_radius;
  if (!report.success) *message = report.message;
  return report.success && std::isfinite(report.final.total);
}

// The projection guard after a P- or Q-step (projection_guard.h): *map is reset (or, with
// halvings, pulled back by `projector`'s midpoint projection with the step's weights) where it
// got worse than `before`, unless it stays within the allowance. Returns the rows reset or pulled
// back; *changed becomes the rows whose face differs from before.
static int GuardStep(const ProjectionGuard& guard, const SurfaceMap& before,
                     const FlipAllowance& allowed, int halvings, const Projector& projector,
                     double beta, double gamma, double kappa, int threads, SurfaceMap* map,
                     int* changed) {
  GuardHalving halving;
  halving.halvings = halvings;
  if (halvings > 0)
    halving.midpoint = [&](const SurfaceMap& a, const SurfaceMap& b) {
      return projector.ProjectMidpoints(a, b, beta, gamma, threads, kappa);
    };
  const ProjectionGuardReport report = guard.Guard(before, map, allowed, halving);
  const int held_back = report.vertices_reverted + report.vertices_halved;
  if (held_back > 0) {
    *changed = 0;
    for (int i = 0; i < map->size(); ++i) *changed += (*map)[i].face != before[i].face;
  }
  return held_back;
}

int Matcher::ProjectP(double beta, double gamma, double feature_scale, int* held_back) {
  ProjectionStats stats;
  if (bijective()) onto_target_->SetSecondary(state_.Ytilde);
  const SurfaceMap before = options_.projection_guard ? state_.P : SurfaceMap();
  const double beta_p = bijective() ? beta : 1.0;
  // κ against the mismatch weight β_p of this call: the injective P-step weighs positions by 1,
  // not β, so its κ is divided by β (0 when β is: no NaN reaches the projection).
  const double kappa = feature_scale * (bijective() ? FeatureKappa(beta)
                                        : beta > 0  ? FeatureKappa(beta) / beta
                                                    : 0);
  const FeatureTerm feature{kappa > 0 ? &feature_source_ : nullptr, kappa};
  state_.P = onto_target_->Project(state_.Y, bijective() ? &source_.V() : nullptr, beta_p, gamma,
                                   &state_.P, options_.threads, &stats, feature);
  if (options_.projection_guard)
    *held_back =
        GuardStep(*guard_p_, before, allowed_p_, options_.projection_guard_halvings, *onto_target_,
                  beta_p, gamma, kappa, options_.threads, &state_.P, &stats.rows_changed_face);
  return stats.rows_changed_face;
}

int Matcher::ProjectQ(double beta, double gamma, double feature_scale, int* held_back) {
  ProjectionStats stats;
  onto_source_->SetSecondary(state_.Y);
  const SurfaceMap before = options_.projection_guard ? state_.Q : SurfaceMap();
  const double kappa = feature_scale * FeatureKappa(beta);
  const FeatureTerm feature{kappa > 0 ? &feature_target_ : nullptr, kappa};
  state_.Q = onto_source_->Project(state_.Ytilde, &target_.V(), beta, gamma, &state_.Q,
                                   options_.threads, &stats, feature);
  if (options_.projection_guard)
    *held_back =
        GuardStep(*guard_q_, before, allowed_q_, options_.projection_guard_halvings, *onto_source_,
                  beta, gamma, kappa, options_.threads, &state_.Q, &stats.rows_changed_face);
  return stats.rows_changed_face;
}

Matcher::FinalProjectionReport Matcher::ProjectFinal() {
  const int k = std::max(0, state_.iteration - 1);  // the weights of the last iteration
  const IterationRecord w = Weights(k);
  const double scale = options_.final_projection_curvature_scale;
  FinalProjectionReport report;
  // The guard's "previous map" is the last iteration's P (Q): rows it resets keep the
  // full-channel step's image, so the read-out folds no more than the initial maps either.
  report.p_changed = ProjectP(w.beta, w.gamma, scale, &report.p_held_back);
  if (bijective()) report.q_changed = ProjectQ(w.beta, w.gamma, scale, &report.q_held_back);
  Publish();
  return report;
}

IterationRecord Matcher::Iterate() {
  const int k = state_.iteration;
  IterationRecord rec = Weights(k);
  rec.iteration = k + 1;
  bool all_steps_ok = true;
  UpdateFeatures(k);  // the late feature (curvature_feature_late_from) from its iteration on

  // P-step: exact projection of (√β y_i, √γ x_i) onto the target embedded with (√β X̃, √γ Ỹ).
  auto t = std::chrono::steady_clock::now();
  rec.p_changed = ProjectP(rec.beta, rec.gamma, 1.0, &rec.p_held_back);
  rec.seconds_p = Seconds(t);

  // Y-step.
  all_steps_ok &=
      SolveInto(*forward_, ForwardStep(rec), &state_.Y, &state_.radius_forward,
                &rec.y_solver_iterations, &rec.y_held_back, &rec.seconds_y, &rec.message);

  if (bijective()) {
    // Q-step, then Ỹ-step: the mirror images.
    t = std::chrono::steady_clock::now();
    rec.q_changed = ProjectQ(rec.beta, rec.gamma, 1.0, &rec.q_held_back);
    rec.seconds_q = Seconds(t);
    all_steps_ok &= SolveInto(*backward_, BackwardStep(rec), &state_.Ytilde,
                              &state_.radius_backward, &rec.ytilde_solver_iterations,
                              &rec.ytilde_held_back, &rec.seconds_ytilde, &rec.message);
  }

  // Energies of the final state of this iteration, all terms with the same P, Q, Y, Ỹ.
  EvaluateInto(&rec);

  rec.rejected = !all_steps_ok || !std::isfinite(rec.total);
  state_.failed_step_streak = rec.rejected ? state_.failed_step_streak + 1 : 0;
  if (state_.failed_step_streak >= options_.max_failed_steps) {
    Publish();
    throw SolveError("deformation step failed " + std::to_string(state_.failed_step_streak) +
                     " outer iterations in a row (last: " + rec.message + ")");
  }

  // Stopping rule: relative decrease below tolerance for `patience` iterations, counted only once
  // the schedules have stopped moving the energy landscape.
  const bool schedules_final =
      options_.beta.Finished(k) && (!bijective() || options_.gamma.Finished(k)) &&
      options_.eta.Finished(k) &&
      (options_.solver_final_stage.from < 0 || k >= options_.solver_final_stage.from) &&
      k >= options_.curvature_feature_late_from;
  if (k > 0 && schedules_final && !rec.rejected) {
    const double decrease =
        (state_.last_energy - rec.total) / std::max(std::abs(state_.last_energy), 1e-300);
    state_.small_decrease_streak =
        decrease < options_.relative_tolerance ? state_.small_decrease_streak + 1 : 0;
  }
  if (!rec.rejected) state_.last_energy = rec.total;
  state_.iteration = k + 1;
  if (diagnose_p_ && (rec.iteration % options_.diagnostics_interval == 0 || Done())) {
    rec.diagnostics = diagnose_p_->Evaluate(state_.P);
    if (diagnose_q_) rec.diagnostics_reverse = diagnose_q_->Evaluate(state_.Q);
  }
  Publish();
  return rec;
}

bool Matcher::Done() const {
  return state_.iteration >= options_.max_iterations ||
         state_.small_decrease_streak >= options_.patience;
}

std::string Matcher::StopReason() const {
  if (state_.small_decrease_streak >= options_.patience)
    return "converged: relative energy decrease below " +
           std::to_string(options_.relative_tolerance) + " for " +
           std::to_string(options_.patience) + " iterations";
  if (state_.iteration >= options_.max_iterations)
    return "reached the iteration limit (" + std::to_string(options_.max_iterations) + ")";
  return "running";
}

void Matcher::Run(
    const std::function<void(const IterationRecord&, const MatchState&)>& on_iteration) {
  while (!Done()) {
    const IterationRecord rec = Iterate();
    if (on_iteration) on_iteration(rec, published_);
  }
}

IterationRecord Matcher::EvaluateCurrent() const {
  IterationRecord rec = Weights(state_.iteration);
  rec.iteration = state_.iteration;
  EvaluateInto(&rec);
  return rec;
}

void Matcher::SetStepObserver(std::function<void(StepReport*)> observer) {
  step_observer_ = std::move(observer);
}

}  // namespace libmatch
