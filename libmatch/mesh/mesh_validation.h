// Validation of a triangle mesh before it enters the method, with precise messages, and LoadMesh:
// read + validate + build a TriangleMesh, refusing invalid input.
#pragma once

#include <string>
#include <vector>

#include "libmatch/mesh/mesh_io.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct MeshProblem {
  enum class Severity { kError, kWarning };
  Severity severity;
  std::string message;  // names the element (vertex, face, edge) and what is wrong
};

struct MeshReport {
  std::vector<MeshProblem> problems;
  std::vector<int> unreferenced_vertices;  // ids of vertices used by no face
  int zero_area_faces = 0;                 // faces with area ≤ 1e-14 × bounding-box diagonal²
  bool ok() const;                         // no kError problem
  // "problem; problem; …" (at most `max_items`, then "and N more").
  std::string Summary(bool errors_only = true, int max_items = 10) const;
};

// Checks V (#V×3) and F (#F×3): empty mesh, NaN/Inf coordinates, indices out of range, repeated
// vertex in a face, non-manifold edges (> 2 faces), inconsistent orientation across an edge,
// non-manifold vertices (incident faces not one edge-connected fan), unreferenced vertices and
// zero-area faces (area ≤ 1e-14 × bounding-box diagonal²). All are errors: every program refuses
// such a mesh (one rule; the elastic energy is undefined on a zero-area face).
MeshReport ValidateMesh(const Vertices& V, const Faces& F);

struct LoadOptions {
  bool triangulate = false;          // split polygons into fans instead of refusing them
  bool remove_unreferenced = false;  // drop unreferenced vertices instead of refusing the mesh
};

struct LoadedMesh {
  TriangleMesh mesh;
  std::vector<int> original_vertex;   // #V: index in the file of each kept vertex
  std::vector<std::string> warnings;  // e.g. zero-area faces, removed vertices
};

// Reads `path`, validates, and returns the mesh; throws InputError "PATH: problem; …" when invalid.
LoadedMesh LoadMesh(const std::string& path, const LoadOptions& options = {});

}  // namespace libmatch
