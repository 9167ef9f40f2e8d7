# Fast variant of ../faust_intra.yaml: beta ramped over 30 outer iterations (not 200) and inexact
# CG-based LM steps, with the refinement terms of ./nonisometric.yaml (see energy.eta). The paper's
# weights with this schedule reached the same or lower error than its 200-iteration schedule on
# FAUST_r 000->010 in ~1/6 of the time (BENCHMARKS.md, "matcher").
# FAUST_r intra-class pair (same subject, different pose). Unlike the paper's injective setting
# (paper §6.1, kept in ../faust_intra.yaml): bijective (gamma 2e4) with soft landmark anchors.
# From our spectral initial maps the injective model makes 3 of the 10 intra pairs worse (000->006:
# 0.023 -> 0.031; 006 holds its arms in front of the chest: the hand maps onto the hip); the
# bijective model with the anchors and the paper's eta 0.01 improves all 10 (mean 0.0204 -> 0.0191;
# without the anchors 002->007 barely improves, 0.02181 -> 0.02178; BENCHMARKS.md, "FAUST_r").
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
  # Refinement settings of ./nonisometric.yaml without its curvature channel and guards (eta
  # 0.0005, not the paper's 0.01, with a late bending stage, fold penalty, tangential mismatch).
  # From the same initial maps they lower every FAUST_r pair against the paper's eta with anchors
  # alone: intra mean 0.01914 -> 0.01667 (002->003 0.01683 -> 0.01244), inter 0.01178 -> 0.01144,
  # at 1.2-1.3x the matching CPU (002->003 7.9 -> 10.2 s; BENCHMARKS.md, "FAUST_r"). The small eta
  # and the fold penalty carry most of it: a larger eta straightens the crumpled initial deformed
  # mesh while beta is small and drags the map off the features.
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
  # meshes towards their partners (with eta 0.01 and no fold penalty or tangential mismatch: all 10
  # pairs improve, 002->007 0.02181 -> 0.02165).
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
  target: ../../../shared/data/faust_r/corres/tr_reg_001.vts
  target_symmetric: ../../../shared/data/faust_r/corres/tr_reg_001.sym.vts
