# FAUST_r intra-class pair (same subject, different pose), paper §6.1: injective, alpha 20, eta 0.01.
# From our spectral initial maps the injective model makes 3 of the 10 intra pairs worse (000->006:
# 0.023 -> 0.034; 006 holds its arms in front of the chest); `--set model=bijective` improves 9 of 10 (mean
# 0.0204 -> 0.0193; BENCHMARKS.md, "Benchmark report").
source: ../../shared/data/faust_r/off/tr_reg_000.off
target: ../../shared/data/faust_r/off/tr_reg_001.off
model: injective
initial_map:
  method: spectral
  # 7 landmarks from the dense ground truth (lines 1, 801, ..., 4801), as in the issue's protocol
  source_landmarks: ../../shared/data/faust_r/corres/tr_reg_000.vts
  target_landmarks: ../../shared/data/faust_r/corres/tr_reg_001.vts
  landmark_lines: [0, 800, 1600, 2400, 3200, 4000, 4800]
energy:
  alpha: 20
  eta: 0.01
  mu: 1
  lambda: 1
  bending: cosine
schedule:
  beta: {kind: linear, start: 1.0e+3, end: 2.0e+5, iterations: 200}
iterations:
  max: 300
solver:
  path: lm
ground_truth:
  type: vts
  source: ../../shared/data/faust_r/corres/tr_reg_000.vts
  target: ../../shared/data/faust_r/corres/tr_reg_001.vts
  target_symmetric: ../../shared/data/faust_r/corres/tr_reg_001.sym.vts
