// Parts of a mesh: a patch of faces cut out as a mesh of its own, with the index of every kept
// vertex in the whole mesh. Partial matching (paper §6.2) maps such a part onto a full shape; the
// index turns a ground truth of the whole mesh into one of the part.
#pragma once

#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct Submesh {
  TriangleMesh mesh;                 // the part: #Vp vertices, #Fp faces, vertices renumbered
  std::vector<int> original_vertex;  // #Vp: index in the whole mesh of each part vertex
  std::vector<int> original_face;    // #Fp: index in the whole mesh of each part face
};

// The faces with keep_face[f] != 0 (#F entries), made a valid part: only the largest
// edge-connected group of them is kept, and at a vertex where the kept faces form several fans
// (a "bow tie", which would make the part non-manifold) only the fan with most faces stays.
// Throws InputError if keep_face has the wrong size or selects nothing.
Submesh ExtractSubmesh(const TriangleMesh& mesh, const std::vector<char>& keep_face);

// keep_face for the faces whose three vertices lie within `radius` of `center` along edges
// (EdgePathDistances, edge_path_distances.h). Throws InputError if center is not a vertex.
std::vector<char> FacesWithinRadius(const TriangleMesh& mesh, int center, double radius);

// The rows of `map` (one SurfacePoint per vertex of the whole mesh) for the part's vertices.
SurfaceMap RestrictMap(const SurfaceMap& map, const Submesh& part);

}  // namespace libmatch
