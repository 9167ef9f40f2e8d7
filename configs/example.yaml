# The bundled example: spot (public domain) → a non-isometrically deformed, independently remeshed
# spot (data/example/README.md). Run from the repository root:
#   build/bin/match --config configs/example.yaml
source: ../data/example/spot.obj
target: ../data/example/spot_deformed.obj
model: bijective
initial_map:
  method: nearest
energy:
  alpha: 20
  eta: 0.002
schedule:
  beta: {kind: linear, start: 1.0e+3, end: 2.0e+5, iterations: 60}
  gamma: {kind: constant, value: 2.0e+4}
iterations:
  max: 80
solver:
  # Inexact (conjugate-gradient) LM steps: 5x faster than sparse Cholesky here, and as accurate
  # (BENCHMARKS.md, "matcher").
  path: lm
  linear_solver: cg
  lm_max_iterations: 3
output:
  directory: out/example
ground_truth:
  type: map
  source: ../data/example/ground_truth.txt
