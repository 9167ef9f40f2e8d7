# Fast variant of ../faust_inter.yaml: the paper's weights, with beta ramped over 30 outer iterations
# (not 200) and inexact CG-based LM steps. On FAUST_r 000->010 this reaches the same or lower
# error than the paper's schedule in ~1/6 of the time (BENCHMARKS.md, "matcher"). Beyond the paper
# (and not in ../faust_inter.yaml, whose schedule was not measured with them): soft landmark anchors.
# FAUST_r inter-class pair (different subjects), paper §6.1: bijective, alpha 20, eta 0.001, gamma 2e4.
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
  eta: 0.001
  mu: 1
  lambda: 1
  bending: cosine
  # Soft landmark anchors (beyond the paper): the 7 initial-map landmarks keep pulling the deformed
  # meshes towards their partners. Over the 9 FAUST_r inter pairs the mean geodesic error falls
  # 0.01393 -> 0.01178, no pair worse (at dd233ca, before ZoomOut step 3 and the LM fix: 0.01369 ->
  # 0.01176, 0.01191 without anchors; BENCHMARKS.md, "FAUST_r").
  landmark_weight: 100
schedule:
  beta: {kind: linear, start: 1.0e+3, end: 2.0e+5, iterations: 30}
  gamma: {kind: constant, value: 2.0e+4}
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
