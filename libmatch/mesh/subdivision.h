// Midpoint (1-to-4) subdivision: every edge gains its midpoint, every triangle becomes four. The
// surface is unchanged (the new vertices lie on the old edges), so maps and geodesics carry over.
#pragma once

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// mesh  #V vertices, #E edges, #F faces → #V + #E vertices, 4·#F faces. Vertex i < #V stays vertex
// i (ground truth on vertex ids still holds); vertex #V + e is the midpoint of mesh.edges() row e.
// Face f becomes faces 4f..4f+3 (three corners, then the middle one), orientation kept.
TriangleMesh MidpointSubdivide(const TriangleMesh& mesh);

}  // namespace libmatch
