# Strongly non-isometric pairs, the paper's way: HOT initial maps (its initializer) refined over its
# 200-iteration beta schedule with exact LM steps, 10-37x the time of fast/nonisometric.yaml, whose
# settings it otherwise shares (bijective, alpha 20, gamma 2e4 as in the paper's Fig. 14, eta 0.0005
# raised late, lambda 5, the fold penalty, soft landmark anchors, the tangential mismatch, the
# curvature alignment and both guards; their reasons and figures are given there).
# From the same HOT maps, against the fast config: SHREC'07 sum curvature error per class airplane
# 0.811 -> 0.778x the initial maps', glasses 0.776 -> 0.624x, plier 0.664 -> 0.660x, teddy 161 ->
# 162 0.923 -> 0.895x; TOSCA man<->woman geodesic error 0.769 -> 0.703x; area distortion and flips
# at or below the initial maps' in every class and on every TOSCA pair (BENCHMARKS.md, "Slow config
# from HOT maps"). From vertex-wise spectral maps the long schedule drifts instead: TOSCA man_02 ->
# woman_02 geodesic error 0.0351 -> 0.0381 (fast: 0.0318), woman_02 -> man_03 0.0326 -> 0.0324
# (0.0293); use the fast config from spectral maps.
# Here: SHREC'07 glasses 42 -> 43.
source: ../../shared/data/shrec07/meshes/42.off
target: ../../shared/data/shrec07/meshes/43.off
model: bijective
initial_map:
  # HOT (hyperbolic orbifold Tutte embedding, cones at the landmarks); closed genus-0 meshes only:
  # hot_or_spectral falls back to the spectral initializer for others
  method: hot
  # SHREC'07 protocol: the first landmarks constrain the initial map, the rest measure the error
  source_landmarks: ../../shared/data/shrec07/landmarks/42.vts
  target_landmarks: ../../shared/data/shrec07/landmarks/43.vts
  landmark_lines: [0, 1, 2, 3, 4]
energy:
  alpha: 20
  eta: 0.0005
  mu: 1
  lambda: 5
  bending: cosine
  fold_weight: 100
  landmark_weight: 100
  mismatch_tangential: 0.01
  curvature_alignment_weight: 3.0e-6
  curvature_alignment_radius: 2
  curvature_feature_quantile: 1
  curvature_feature_smoothing: 3
schedule:
  beta: {kind: linear, start: 1.0e+3, end: 2.0e+5, iterations: 200}
  gamma: {kind: constant, value: 2.0e+4}
  eta: {kind: linear, start: 0.0005, end: 0.005, iterations: 1, from: 200}
iterations:
  max: 300
  fold_guard: true
  projection_guard: true
  final_projection: true
# Exact LM steps: sparse Cholesky, at most 3 LM iterations per deformation step
solver:
  path: lm
ground_truth:
  type: landmarks
  source: ../../shared/data/shrec07/landmarks/42.vts
  target: ../../shared/data/shrec07/landmarks/43.vts
  skip_landmarks: 5
