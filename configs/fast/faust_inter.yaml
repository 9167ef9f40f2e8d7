# Fast variant of ../faust_inter.yaml: beta ramped over 30 outer iterations (not 200) and inexact
# CG-based LM steps, with the refinement terms of ./nonisometric.yaml (see energy.eta). The paper's
# weights with this schedule reached the same or lower error than its 200-iteration schedule on
# FAUST_r 000->010 in ~1/6 of the time (BENCHMARKS.md, "matcher"). Beyond the paper (and not in
# ../faust_inter.yaml, which keeps the paper's settings): the fold penalty, tangential mismatch,
# late bending stage and soft landmark anchors.
# FAUST_r inter-class pair (different subjects), paper §6.1: bijective, alpha 20, gamma 2e4.
# Paths point at ../shared/data beside the checkout (research-only data, never in this repo).
source: ../../../shared/data/faust_r/off/tr_reg_000.off
target: ../../../shared/data/faust_r/off/tr_reg_010.off
model: bijective
initial_map:
  method: spectral
  # 7 landmarks from the dense ground truth (lines 1, 801, ..., 4801), as in the issue's protocol
  source_landmarks: ../../../shared/data/faust_r/corres/tr_reg_000.vts
  target_landmarks: ../../../shared/data/faust_r/corres/tr_reg_010.vts
  landmark_lines: [0, 800, 1600, 2400, 3200, 4000, 4800]
  spectral:
    # ZoomOut 20 -> 150 in steps of 3 (the library's default is 2): 2/3 of its work, no worse here
    # (mean geodesic error 000->010 0.01146 -> 0.01100, 000->004 0.01118 -> 0.01112 at main b942708;
    # BENCHMARKS.md, "energy core").
    zoomout_step: 3
energy:
  alpha: 20
  # Refinement settings of ./nonisometric.yaml without its curvature channel and guards (eta
  # 0.0005 with a late bending stage, fold penalty, tangential mismatch). From the same initial maps
  # they lower every FAUST_r pair against the paper's eta 0.001 with anchors alone: inter mean
  # 0.01178 -> 0.01144 (000->010 0.011005 -> 0.010817), intra 0.01914 -> 0.01667, at 1.2-1.3x the
  # matching CPU (000->010 8.7 -> 10.6 s; end to end with evaluation 1.11x CPU; BENCHMARKS.md,
  # "FAUST_r", "matcher"). The small eta and the fold penalty carry most of it: a larger eta
  # straightens the crumpled initial deformed mesh while beta is small and drags the map off the
  # features.
  eta: 0.0005
  mu: 1
  lambda: 1
  bending: cosine
  # Fold penalty (beyond the paper): pushes back deformed triangles whose normal opposes the
  # target's where they map (cosine bending has no gradient at a fully folded hinge).
  fold_weight: 100
  # Tangentially relaxed mismatch (beyond the paper): an offset along the target costs 0.01 of one
  # across it, so the deformed mesh can slide along the target.
  mismatch_tangential: 0.01
  # Soft landmark anchors (beyond the paper): the 7 initial-map landmarks keep pulling the deformed
  # meshes towards their partners. Over the 9 FAUST_r inter pairs (eta 0.001, no fold penalty or
  # tangential mismatch) the mean geodesic error falls 0.01393 -> 0.01178, no pair worse (at
  # dd233ca, before ZoomOut step 3 and the LM fix: 0.01369 -> 0.01176, 0.01191 without anchors).
  landmark_weight: 100
schedule:
  beta: {kind: linear, start: 1.0e+3, end: 2.0e+5, iterations: 30}
  gamma: {kind: constant, value: 2.0e+4}
  # Late bending stage: once beta is at its end, a 10x bending weight aligns creases in the
  # remaining slide along the target.
  eta: {kind: linear, start: 0.0005, end: 0.005, iterations: 1, from: 30}
iterations:
  max: 50
solver:
  path: lm
  linear_solver: cg
  lm_max_iterations: 2
ground_truth:
  type: vts
  source: ../../../shared/data/faust_r/corres/tr_reg_000.vts
  target: ../../../shared/data/faust_r/corres/tr_reg_010.vts
  target_symmetric: ../../../shared/data/faust_r/corres/tr_reg_010.sym.vts
