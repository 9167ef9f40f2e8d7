# Partial matching (paper §6.2): a part of a shape mapped into a whole one. Injective model and no
# unit-area scaling; alpha is divided by the source area s and beta by s·s̃ internally.
# As shipped: the head of spot (data/example/spot_head.obj, cut from spot.obj by
#   build/bin/extract-part --mesh data/example/spot.obj --center 1453 --radius 0.95 \
#     --output data/example/spot_head.obj --map data/example/ground_truth.txt \
#     --map-target data/example/spot_deformed.obj --map-output data/example/ground_truth_head.txt)
# into the whole deformed, remeshed spot of the bundled example, with its exact ground truth.
# The paper's own case (Fig. 15, the tail of a SHREC'07 airplane into the whole airplane): cut the
# part with extract-part --rotate ... --index-output gt.txt, then set source to the part, target to
# the airplane, ground_truth {type: v2v, source: gt.txt} (docs/partial.md).
source: ../data/example/spot_head.obj
target: ../data/example/spot_deformed.obj
model: injective
unit_area: false
initial_map:
  method: nearest
energy:
  alpha: 20
  eta: 0.002
schedule:
  beta: {kind: linear, start: 1.0e+3, end: 2.0e+5, iterations: 60}
iterations:
  max: 100
solver:
  path: lm
  linear_solver: cg
  lm_max_iterations: 3
ground_truth:
  type: map
  source: ../data/example/ground_truth_head.txt
