// A renumbering of a mesh's vertices and faces for memory locality, and the translation of
// per-vertex data and surface maps between the original and the renumbered mesh.
//
// Why: the deformation steps gather and scatter per-vertex blocks through the faces, hinges and
// map rows. Remeshed or subdivided meshes number their vertices with no regard to position, so
// above ≈ 20K vertices nearly every such access misses the cache (BENCHMARKS.md, matcher
// scaling). After SpatialReordering, vertices follow a Z-order (Morton) curve through the bounding
// box and faces follow their smallest vertex, so neighbours on the surface are neighbours in
// memory.
//
// The renumbering depends only on the geometry and connectivity, not on the input numbering:
// two numberings of the same mesh (same positions) give the same renumbered mesh, corner order
// included. Vertices at exactly the same position are the one exception (ordered by input id).
#pragma once

#include <cstdint>
#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// Morton (Z-order) codes of the rows of V (#V×3) in their bounding cube, 21 bits per axis: #V.
// Sorting by them puts points that are close in space close in the order.
std::vector<std::uint64_t> MortonCodes(const Vertices& V);

class MeshReordering {
 public:
  MeshReordering() = default;  // of the empty mesh
  // The identity on `mesh` (no renumbering).
  static MeshReordering Identity(const TriangleMesh& mesh);

  // New vertex v' = the v'-th in Morton order of the positions (21 bits per axis of the bounding
  // cube; ties by position, then input id). New faces are sorted by their sorted corner ids and
  // start at their smallest corner (cyclic rotation, orientation kept).
  static MeshReordering Spatial(const TriangleMesh& mesh);

  int num_vertices() const { return static_cast<int>(old_vertex_.size()); }
  int num_faces() const { return static_cast<int>(old_face_.size()); }

  // The renumbered mesh: vertex i is mesh vertex OriginalVertex(i), face f is mesh face
  // OriginalFace(f) with its corners rotated. `mesh` must be the mesh this was built from.
  TriangleMesh Apply(const TriangleMesh& mesh) const;

  int ReorderedVertex(int original) const { return new_vertex_[original]; }
  int OriginalVertex(int reordered) const { return old_vertex_[reordered]; }
  int ReorderedFace(int original) const { return new_face_[original]; }
  int OriginalFace(int reordered) const { return old_face_[reordered]; }

  // Per-vertex rows (#V×3, e.g. deformed positions) between the two numberings.
  Vertices RowsToReordered(const Vertices& original) const;
  Vertices RowsToOriginal(const Vertices& reordered) const;

  // A point on the mesh (face and barycentrics) between the two numberings; exact (barycentrics
  // are only permuted).
  SurfacePoint PointToReordered(const SurfacePoint& original) const;
  SurfacePoint PointToOriginal(const SurfacePoint& reordered) const;

 private:
  std::vector<int> new_vertex_, old_vertex_;  // #V each, inverse permutations
  std::vector<int> new_face_, old_face_;      // #F each, inverse permutations
  // #F, by reordered face: its corner k is corner (k + rotation) mod 3 of the original face.
  std::vector<unsigned char> rotation_;
};

// A map whose rows are the vertices of one mesh (`rows`) and whose points lie on another
// (`faces`; P: rows = source, faces = target), between the numberings.
SurfaceMap MapToReordered(const SurfaceMap& original, const MeshReordering& rows,
                          const MeshReordering& faces);
SurfaceMap MapToOriginal(const SurfaceMap& reordered, const MeshReordering& rows,
                         const MeshReordering& faces);

}  // namespace libmatch
