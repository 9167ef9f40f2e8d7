// Isotropic remeshing (CGAL Polygon Mesh Processing behind an Eigen interface): a new, independent
// triangulation of the same surface, for test pairs and the bundled example.
#pragma once

#include "libmatch/mesh/mesh_io.h"

namespace libmatch {

// Remeshes (V #V×3, F #F×3) towards edges of length `target_edge_length` with `iterations`
// rounds of split/collapse/flip/smooth, keeping vertices on the input surface. Deterministic.
MeshData IsotropicRemesh(const Vertices& V, const Faces& F, double target_edge_length,
                         int iterations = 5);

}  // namespace libmatch
