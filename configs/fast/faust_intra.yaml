# Fast variant of ../faust_intra.yaml: the paper's weights, with beta ramped over 30 outer iterations
# (not 200) and inexact CG-based LM steps. On FAUST_r 000->010 this reaches the same or lower
# error than the paper's schedule in ~1/6 of the time (BENCHMARKS.md, "matcher").
# FAUST_r intra-class pair (same subject, different pose). Unlike the paper's injective setting
# (paper §6.1, kept in ../faust_intra.yaml): bijective (gamma 2e4) with soft landmark anchors.
# From our spectral initial maps the injective model makes 3 of the 10 intra pairs worse (000->006:
# 0.023 -> 0.031; 006 holds its arms in front of the chest: the hand maps onto the hip); this
# setting improves all 10 (mean 0.0204 -> 0.0191; without the anchors 002->007 barely improves,
# 0.02181 -> 0.02178; BENCHMARKS.md, "FAUST_r").
source: ../../../shared/data/faust_r/off/tr_reg_000.off
target: ../../../shared/data/faust_r/off/tr_reg_001.off
model: bijective
initial_map:
  method: spectral
  # 7 landmarks from the dense ground truth (lines 1, 801, ..., 4801), as in the issue's protocol
  source_landmarks: ../../../shared/data/faust_r/corres/tr_reg_000.vts
  target_landmarks: ../../../shared/data/faust_r/corres/tr_reg_001.vts
  landmark_lines: [0, 800, 1600, 2400, 3200, 4000, 4800]
energy:
  alpha: 20
  eta: 0.01
  mu: 1
  lambda: 1
  bending: cosine
  # Soft landmark anchors (beyond the paper): the 7 initial-map landmarks keep pulling the deformed
  # meshes towards their partners (all 10 pairs improve, 002->007 0.02181 -> 0.02165).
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
  target: ../../../shared/data/faust_r/corres/tr_reg_001.vts
  target_symmetric: ../../../shared/data/faust_r/corres/tr_reg_001.sym.vts
