// Edge-collapse simplification (CGAL Surface_mesh_simplification behind an Eigen interface) that
// keeps a subset of the input vertices: every collapse moves the merged vertex onto one of the
// two endpoints, so each coarse vertex sits exactly on an input vertex (hence on the input
// surface).
#pragma once

#include <vector>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct CollapsedMesh {
  Vertices V;  // #Vc×3 coarse positions (rows of the input V)
  Faces F;     // #Fc×3
  Eigen::VectorXi
      input_vertex;  // #Vc: the input vertex each coarse vertex sits on (V.row(c) == Vin.row(id))
};

// Collapses the shortest edges of (V #V×3, F #F×3) until at most `target_vertices` remain, or no
// further collapse is valid. CGAL's link condition keeps the topology (genus, boundary loops);
// collapses that would flip a face normal by more than 90° are skipped; boundary vertices are kept
// over interior ones, and the vertices in `keep` are never removed (an edge between two of them is
// not collapsed). Deterministic. Throws InputError for a non-manifold input.
CollapsedMesh CollapseEdges(const Vertices& V, const Faces& F, int target_vertices,
                            const std::vector<int>& keep);

}  // namespace libmatch
