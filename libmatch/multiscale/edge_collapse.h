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

// Which edge collapses first.
enum class CollapseCost {
  // Quadric error (Garland & Heckbert 1997) at the endpoint kept: the summed squared distances of
  // that point to the planes of the input triangles merged into both endpoints (boundary edges
  // weighted 100×), plus 0.01 × the squared edge length so that flat regions collapse evenly
  // (shortest first) instead of into slivers. Flat regions go first; tips (hands, feet) and
  // creases are kept.
  kQuadric,
  // Edge length: the shortest edge first (an even edge length; thin parts collapse to slivers).
  kEdgeLength,
};

// Collapses the edges of (V #V×3, F #F×3), cheapest first by `cost`, until at most
// `target_vertices` remain, or no further collapse is valid. CGAL's link condition keeps the
// topology (genus, boundary loops); collapses that would flip a face normal by more than 90° are
// skipped; boundary vertices are kept over interior ones, and the vertices in `keep` are never
// removed (an edge between two of them is not collapsed). Between two free endpoints the quadric
// cost keeps the one of smaller error, the edge-length cost the first. Deterministic. Throws
// InputError for a non-manifold input.
CollapsedMesh CollapseEdges(const Vertices& V, const Faces& F, int target_vertices,
                            const std::vector<int>& keep,
                            CollapseCost cost = CollapseCost::kQuadric);

}  // namespace libmatch
