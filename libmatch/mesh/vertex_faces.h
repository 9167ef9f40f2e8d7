// The faces around each vertex of a triangle mesh, in compressed rows: the faces of vertex v are
// faces[start[v]], …, faces[start[v + 1] − 1], in increasing face order. Built once for repeated
// neighbourhood queries (patch growth, re-checking the triangles around moved vertices).
#pragma once

#include <vector>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct VertexFaces {
  std::vector<int> start;  // #V+1 offsets into faces
  std::vector<int> faces;  // 3·#F face ids, grouped by vertex

  VertexFaces() = default;
  // F: #F×3 faces on num_vertices vertices.
  VertexFaces(const Faces& F, int num_vertices);
  explicit VertexFaces(const TriangleMesh& mesh) : VertexFaces(mesh.F(), mesh.num_vertices()) {}

  const int* begin(int v) const { return faces.data() + start[v]; }
  const int* end(int v) const { return faces.data() + start[v + 1]; }
};

}  // namespace libmatch
