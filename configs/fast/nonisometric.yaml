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
  # Area stiffness of the membrane (lambda in W, paper eq. 7; the paper uses lambda = mu = 1): 4
  # keeps the deformed triangles' areas closer to the source's while the curvature alignment below
  # slides the mesh along the target. From the same initial maps, with the alignment, lambda 1 -> 4:
  # spectral SHREC'07 area distortion teddy 0.214 -> 0.149 (initial maps 0.155), glasses 0.245 ->
  # 0.169, airplane 0.548 -> 0.487, at Σ curvature error teddy 0.703 -> 0.737x, airplane 0.557 ->
  # 0.620x, glasses 0.740 -> 0.765x the initial maps'; TOSCA geodesic error 0.843 -> 0.868x
  # (spectral), 0.759 -> 0.768x (HOT) (BENCHMARKS.md, "Non-isometric pairs"). 5 with the sharper
  # feature below (3 smoothing rounds, not 5): it takes back the area the sharper feature adds
  # (spectral teddy 0.170 at lambda 4 with 2 rounds, 0.150 here).
  lambda: 5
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
  # Curvature alignment in the deformation steps (beyond the paper; energy/curvature_alignment.h):
  # each deformed vertex is pulled along the gradient of the other surface's signed mean curvature
  # towards where it matches its own, + w*beta*m_i*(H~(y_i) - H_i)^2 linearised on the face of its
  # anchor, the slide clamped to 2 mean edge lengths (cotangent H at unit area; its clamp and
  # smoothing: below). The deformed meshes carry the alignment, so the maps are their plain
  # projections; the projection's own curvature channel (energy.curvature_feature_weight) is off.
  # Against the previous setting (that channel, w 1e-5 read out at 0.25x, lambda 1), from the same
  # initial maps, Σ curvature error per class: from spectral maps airplane 0.658 -> 0.620x the
  # initial maps', glasses 0.784 -> 0.765x, plier 0.970 -> 0.971x, teddy 0.749 -> 0.737x (area 0.215
  # -> 0.149, now below the initial maps' 0.155); from HOT maps airplane 0.841 -> 0.816x, glasses
  # 0.754 -> 0.729x, plier 0.737 -> 0.690x, teddy 161 -> 162 0.901 -> 0.941x; TOSCA geodesic error
  # 0.834 -> 0.868x (spectral), 0.892 -> 0.768x (HOT); flips <= the initial maps' in every class and
  # on every TOSCA pair (BENCHMARKS.md, "Non-isometric pairs"; docs/nonisometric.md, "Curvature
  # alignment in the deformation steps").
  curvature_alignment_weight: 3.0e-6
  curvature_alignment_radius: 2
  # The alignment's feature: H unclamped (the default clamp at the 99th percentile of |H| is for the
  # projection's global channel; clamped, the alignment is blind to isolated spikes: on the held-out
  # SHREC'07 pair glasses 43 -> 41 from spectral maps 11 source vertices stayed on one valence-3
  # target vertex of |H| 596 and carried 66 % of the squared curvature error, 0.925x the initial
  # map's, harmonic 0.523x; unclamped 0.456x), averaged over 3 rounds of 1-ring (not 5: a sharper
  # feature aligns more, at more area distortion, which lambda 5 takes back). Against 5 rounds,
  # clamped, lambda 4, from the same initial maps, Σ curvature error per class: from spectral maps
  # airplane 0.620 -> 0.594x, glasses 0.765 -> 0.727x, plier 0.971 -> 0.958x, teddy 0.737 -> 0.703x
  # (area 0.149 -> 0.150, initial 0.155), TOSCA geodesic 0.868 -> 0.863x (man_02 -> woman_02 0.0322
  # -> 0.0318, harmonic 0.0324); from HOT maps airplane 0.816 -> 0.811x, glasses 0.729 -> 0.776x,
  # plier 0.690 -> 0.664x, teddy 161 -> 162 0.941 -> 0.923x, TOSCA 0.768 -> 0.769x; on the reverse
  # SHREC'07 pairs (not tuned on) lower in every class, spectral glasses 0.894 -> 0.637x, HOT
  # airplane 0.858 -> 0.840x. Fewer rounds trade plier's gain against TOSCA: the raw H (0 rounds)
  # brings spectral plier to 0.827x but raises TOSCA geodesic error on every pair (0.917x). Exact
  # late LM steps (solver.final_stage) move no class figure by more than 0.01 at 2.7-4.4x the time
  # (BENCHMARKS.md, "Non-isometric pairs"; docs/nonisometric.md, "Held-out pairs", "Converged late
  # steps and the feature's smoothing").
  curvature_feature_quantile: 1
  curvature_feature_smoothing: 3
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
  # The maps are read out of the final deformed meshes (plain projections, the projection guard
  # applied), not the last P-/Q-steps.
  final_projection: true
solver:
  path: lm
  linear_solver: cg
  lm_max_iterations: 2
ground_truth:
  type: landmarks
  source: ../../../shared/data/shrec07/landmarks/161.vts
  target: ../../../shared/data/shrec07/landmarks/162.vts
  skip_landmarks: 9
