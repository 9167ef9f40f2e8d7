// Reversibility of a pair of maps P: source → target (#V rows on the target) and Q: target →
// source (#Ṽ rows on the source), DESIGN §6. With X, X̃ the vertex positions and M the lumped
// masses, both meshes at unit total area:
//   target_round_trip = ‖Q P X̃ − X̃‖_X̃   (target vertex j → Q → source point → P → target)
//   source_round_trip = ‖P Q X − X‖_X     (source vertex i → P → target point → Q → source)
// Here "P X̃" is P applied to the per-target-vertex positions (one point per source vertex), and Q
// applied to that gives one point per target vertex. Both are 0 for inverse vertex-to-vertex maps.
#pragma once

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct Reversibility {
  double target_round_trip = 0.0;  // ‖QPX̃ − X̃‖_X̃
  double source_round_trip = 0.0;  // ‖PQX − X‖_X
};

Reversibility ComputeReversibility(const TriangleMesh& source, const TriangleMesh& target,
                                   const SurfaceMap& P, const SurfaceMap& Q);

}  // namespace libmatch
