// Reading and writing triangle meshes: OFF, OBJ (v, vt, vn, f with v, v/t, v//n, v/t/n, negative
// indices, CRLF line endings) and PLY (ASCII, binary little- and big-endian).
//
// Readers parse; they do not judge geometry. ValidateMesh (mesh_validation.h) reports the problems,
// and LoadMesh (below) does both and refuses invalid meshes with every problem named.
#pragma once

#include <string>
#include <vector>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct MeshData {
  Vertices V;  // #V×3 positions
  Faces F;     // #F×3 vertex ids, 0-based
};

struct ReadOptions {
  // Polygons with more than three corners are an error unless this is set; then they are split
  // into a fan around their first corner.
  bool triangulate = false;
};

// Throws InputError "PATH:LINE: what" (or "PATH: element N: what" for binary PLY) on any
// syntax problem: unknown format, truncated or empty file, non-numeric values, indices out of
// range, non-triangle faces (unless options.triangulate), NaN/Inf coordinates.
MeshData ReadMesh(const std::string& path, const ReadOptions& options = {});

// A polygon mesh as read: faces of any size ≥ 3 (triangles, quads, mixed), never split.
struct PolygonMeshData {
  Vertices V;                           // #V×3 positions
  std::vector<std::vector<int>> faces;  // 0-based vertex ids per face, in file order
};

// OFF, OBJ or PLY with polygons kept; the same syntax checks and messages as ReadMesh.
PolygonMeshData ReadPolygonMesh(const std::string& path);

// Writes .off or .obj (by extension) with round-trip precision, atomically. Throws InputError on
// another extension or a face id outside [0, #V).
void WritePolygonMesh(const std::string& path, const Vertices& V,
                      const std::vector<std::vector<int>>& faces);

// Writes by extension (.off, .obj, .ply — ASCII; .ply binary little-endian when `binary_ply`), with
// round-trip precision, atomically (temporary file, then rename).
void WriteMesh(const std::string& path, const Vertices& V, const Faces& F, bool binary_ply = false);

}  // namespace libmatch
