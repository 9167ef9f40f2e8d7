# The harmonic (RHM-style) baseline of ./faust_inter.yaml: the same pair, initial maps, mismatch,
# reversibility, projection and schedules, with alpha times the Dirichlet energy of the deformed
# mesh in place of the elastic W_def (energy.model: harmonic; no bending term, so eta is unused).
# The peer method of the paper's comparison (Ezuz, Solomon, Ben-Chen, TOG 2019), in this harness.
source: ../../../shared/data/faust_r/off/tr_reg_000.off
target: ../../../shared/data/faust_r/off/tr_reg_010.off
model: bijective
initial_map:
  method: spectral
  # 7 landmarks from the dense ground truth (lines 1, 801, ..., 4801), as in the issue's protocol
  source_landmarks: ../../../shared/data/faust_r/corres/tr_reg_000.vts
  target_landmarks: ../../../shared/data/faust_r/corres/tr_reg_010.vts
  landmark_lines: [0, 800, 1600, 2400, 3200, 4000, 4800]
energy:
  alpha: 20
  eta: 0.001
  mu: 1
  lambda: 1
  bending: cosine
  model: harmonic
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
