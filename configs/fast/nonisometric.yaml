# Fast variant of ../nonisometric.yaml: the same weights, with beta ramped over 30 outer iterations
# (not 200) and inexact CG-based LM steps. On FAUST_r 000->010 this reaches the same or lower
# error than the paper's schedule in ~1/6 of the time (BENCHMARKS.md, "matcher").
# Strongly non-isometric pairs: bijective, alpha 20, gamma 2e4 as in the paper's Fig. 14, with a smaller
# bending weight (eta 0.0005, not 0.002), the fold penalty and soft landmark anchors (issue 14).
# Here: SHREC'07 teddy 161 -> 162.
source: ../../../shared/data/shrec07/meshes/161.off
target: ../../../shared/data/shrec07/meshes/162.off
model: bijective
initial_map:
  method: spectral
  # SHREC'07 protocol: the first landmarks constrain the initial map, the rest measure the error
  source_landmarks: ../../../shared/data/shrec07/landmarks/161.vts
  target_landmarks: ../../../shared/data/shrec07/landmarks/162.vts
  landmark_lines: [0, 1, 2, 3, 4, 5, 6, 7, 8]
  # Landmark-guided ZoomOut, the setting chosen per pair by the maps' round-trip error (no ground
  # truth): on SHREC'07 the initial error falls from 0.102 to 0.049 (mean over the 24 pairs; glasses
  # alone get worse, 0.026 -> 0.040; BENCHMARKS.md, "Benchmark report")
  spectral: {landmark_guidance: select}
energy:
  alpha: 20
  # Smaller than the paper's Fig. 14 value (0.002): from our vertex-wise spectral initial maps the
  # bending term first straightens the crumpled initial deformed mesh and drags the map off the
  # features while beta is small; 0.0005 lowered curvature error, flips and area distortion on
  # TOSCA man<->woman (BENCHMARKS.md, "Non-isometric pairs") and, against 0.002 with the fold
  # penalty, geodesic error, flips and area distortion on SHREC'07 glasses 41->43 (0.0390 -> 0.0341,
  # 949 -> 243 flips) and airplane 61->63 (0.0344 -> 0.0297, 344 -> 160; runs of commit 9217188). From smooth HOT initial maps 0.002 is no better overall
  # (SHREC'07 curvature error a little lower, TOSCA geodesic error higher; "Targets from HOT").
  eta: 0.0005
  mu: 1
  lambda: 1
  bending: cosine
  # Fold penalty (beyond the paper): deformed triangles whose normal opposes the target's normal
  # where they map are pushed back; cosine bending has no gradient at a fully folded hinge and the
  # membrane cannot see orientation, so without it most folds of the initial map persist.
  fold_weight: 100
  # Soft landmark anchors (beyond the paper): the initializer's landmarks keep pulling the deformed
  # meshes towards their partners during refinement; with them the mean geodesic error on the six
  # TOSCA man<->woman pairs falls to 0.88x the initial maps' (0.90x without; BENCHMARKS.md,
  # "Non-isometric pairs").
  landmark_weight: 100
  # Tangentially relaxed mismatch (beyond the paper; point-to-plane): a deformed vertex's offset
  # along the target costs 0.01 of its offset across it, so a deformation step slides the mesh along
  # the target (not ~gradient/beta per outer iteration). With the late bending stage (schedule.eta)
  # and the fold guard, SHREC'07 sum curvature error per class against the settings without the two:
  # from spectral maps airplane 0.958 -> 0.870x the initial maps', glasses 0.956 -> 0.934x, plier
  # 0.985 -> 0.973x, teddy 1.011 -> 0.999x; from HOT maps glasses 0.899 -> 0.826x, plier 0.972 ->
  # 0.948x, airplane 1.005 -> 1.009x; TOSCA mean geodesic error 0.883 -> 0.874x (spectral), 0.861
  # -> 0.857x (HOT) (BENCHMARKS.md, "Non-isometric pairs").
  mismatch_tangential: 0.01
  # Curvature feature channel (beyond the paper): the P- and Q-steps also match the signed mean
  # curvature, + w*beta*|P H~ - H|^2 per row (cotangent H at unit area, clamped at the 99th
  # percentile of |H|, 5 rounds of 1-ring averaging; docs/nonisometric.md). SHREC'07 sum curvature
  # error per class, without -> with it, from spectral maps: airplane 0.890 -> 0.656x the initial
  # maps', glasses 0.937 -> 0.832x, plier 0.981 -> 0.972x, teddy 0.990 -> 0.752x (the robust
  # estimator agrees); from HOT maps: airplane 1.008 -> 0.825x, glasses 0.825 -> 0.719x, plier
  # 0.938 -> 0.854x, teddy 0.992 -> 0.904x. Geodesic error per class within -6 % .. +7 % (HOT
  # glasses 0.0693 -> 0.0742), TOSCA 0.870x -> 0.850x (spectral), 0.884x -> 0.881x (HOT); area
  # distortion rises (spectral teddy 0.144 -> 0.225, above its initial maps' 0.155) (BENCHMARKS.md,
  # "Non-isometric pairs"). The weight is 1e-5 during the run, read out at a quarter of it
  # (iterations.final_projection_curvature_scale below).
  curvature_feature_weight: 1.0e-5
  curvature_feature_smoothing: 5
schedule:
  beta: {kind: linear, start: 1.0e+3, end: 2.0e+5, iterations: 30}
  gamma: {kind: constant, value: 2.0e+4}
  # Late bending stage: once beta is at its end (the deformed mesh lies on the target), a 10x
  # bending weight makes the remaining slide align creases rather than only lower the membrane
  # distortion; early, a large eta straightens the crumpled initial deformed mesh (see energy.eta).
  eta: {kind: linear, start: 0.0005, end: 0.005, iterations: 1, from: 30}
iterations:
  max: 50
  # Two guards (beyond the paper). The fold guard shortens a deformation step locally where it
  # would fold a triangle or shrink one below energy.fold_margin (triangles on or next to a fold are
  # left to the fold penalty): with the settings above, from HOT initial maps flipped triangles fall
  # 786 -> 165 on SHREC'07 airplane (sum) and 421 -> 4 on teddy 161 -> 162 (initial maps: 1, 0),
  # TOSCA mean 429 -> 275, at a TOSCA geodesic error of 0.857x the initial maps' instead of 0.805x;
  # from spectral maps teddy's sum 1232 -> 640. The projection guard resets a P- or Q-step that
  # would leave more flipped, or more flipped or degenerate, mapped triangles than the initial map
  # to the previous map at the corners of the triangles it made worse, so the maps never fold more
  # than the initial ones: added to the fold guard, from HOT maps flipped triangles airplane 165 ->
  # 0, teddy 4 -> 0, TOSCA mean 275 -> 4 (initial 16), sum curvature error per class within 1 %,
  # TOSCA geodesic error 0.857x -> 0.884x and area distortion up (TOSCA 0.460 -> 0.750, airplane
  # 0.791 -> 1.150; HOT's 1.060, 1.391); from spectral maps curvature airplane 0.870 -> 0.888x,
  # teddy 0.999 -> 0.986x, TOSCA geodesic 0.874x -> 0.868x. The projection guard alone reaches
  # 0.833x on TOSCA from HOT but leaves spectral teddy's area distortion above its initial map's
  # (0.234 against 0.228) (BENCHMARKS.md, "Non-isometric pairs").
  fold_guard: true
  projection_guard: true
  # The maps are read out of the final deformed meshes (not the last P-/Q-steps) with the curvature
  # channel at 0.25x its run weight (1e-5 -> 2.5e-6; beyond the paper). A strong channel during the
  # run pulls the deformed meshes further onto the features; read out at full weight, its rows sit
  # on curvature-matching points the smooth deformation does not follow (area distortion, flips),
  # read out without it, the map gives back most of the gain (at w 3e-6 the deformed meshes carry
  # 1-89 % of it per class, median 30 %). Against w 3e-6 with the last P-/Q-steps, from the same
  # initial maps (runs of branch plainread): from HOT maps Σ curvature error plier 0.854 -> 0.737x
  # the initial maps', airplane 0.825 -> 0.841x, glasses 0.719 -> 0.754x (geodesic 0.0742 -> 0.0794,
  # area 0.294 -> 0.346), teddy 161 -> 162 0.904 -> 0.901x, TOSCA geodesic 0.879x -> 0.890x; from
  # spectral maps glasses 0.832 -> 0.784x, airplane 0.656 -> 0.658x, plier 0.972 -> 0.970x, teddy
  # 0.752 -> 0.749x (area 0.225 -> 0.215, still above its initial maps' 0.155; flips 206 -> 104),
  # TOSCA geodesic 0.850x -> 0.833x. Flips stay <= the initial maps' (the projection guard also
  # guards the read-out) (docs/nonisometric.md, "Reading the map out of the deformed meshes").
  final_projection: true
  final_projection_curvature_scale: 0.25
solver:
  path: lm
  linear_solver: cg
  lm_max_iterations: 2
ground_truth:
  type: landmarks
  source: ../../../shared/data/shrec07/landmarks/161.vts
  target: ../../../shared/data/shrec07/landmarks/162.vts
  skip_landmarks: 9
