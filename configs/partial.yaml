# Partial matching (paper §6.2): injective model, no unit-area scaling; alpha is divided by the
# source area s and beta by s·s̃ internally, so the paper's SHREC parameters apply unchanged.
# As shipped it maps airplane 61 onto airplane 62 with the partial-matching normalisation; for a
# real partial case point `source` at a part of a mesh (e.g. the paper's tail of an airplane).
# The initial map is a nearest-point projection, as in the paper (after rotating the part into place).
source: ../../shared/data/shrec07/meshes/61.off
target: ../../shared/data/shrec07/meshes/62.off
model: injective
unit_area: false
initial_map:
  method: nearest
energy:
  alpha: 20
  eta: 0.1
schedule:
  beta: {kind: constant, value: 1.0e+3}
iterations:
  max: 300
