// The orientation of one mapped triangle, for callers that re-check single triangles (the
// projection guard, driver/projection_guard.h). Source triangle t with corners F(t, 0..2) is mapped
// by a SurfaceMap P (source → target) to the triangle of its corners' images. Its reference normal
// is the normal of a target face containing all three mapped corners — the first such face in
// corner 0's list of faces (the faces around a target vertex, in face order, when the corner sits
// on it; else its own face) — or, if none exists, the normalised sum over the three corners of the
// target's area-weighted vertex normals interpolated barycentrically. The mapped triangle is
// degenerate when 0.5·|e1×e2| ≤ degenerate_ratio · its rest area (e1, e2: its edges from corner
// 0), else flipped when e1×e2 points against the reference normal. The all-triangles functions
// MappedTriangleNormals and CheckOrientation (distortion.h) are built on this class, so the two
// cannot drift apart.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/mesh/vertex_faces.h"

namespace libmatch {

class MappedTriangleOrientation {
 public:
  // Ordered ok < degenerate < flipped (the projection guard's order).
  enum State : int { kOk = 0, kDegenerate = 1, kFlipped = 2 };

  // Built once per (source, target) pair: the target's vertex normals and faces around each
  // vertex. Keeps references to both meshes, which must outlive it.
  MappedTriangleOrientation(const TriangleMesh& source, const TriangleMesh& target,
                            double degenerate_ratio = 1e-12);

  // The unit reference normal (zero if the normal sum vanishes) of source face f under `map`
  // (#V(source) rows on target faces; not checked here, see SurfaceMap::Check).
  Eigen::Vector3d ReferenceNormal(int f, const SurfaceMap& map) const;

  // The state of source face f under `map`. images: #V(source)×3, map.Apply(target.V(),
  // target.F()). mapped_area, when given, receives the mapped triangle's area 0.5·|e1×e2|.
  State Of(int f, const SurfaceMap& map, const Vertices& images,
           double* mapped_area = nullptr) const;

 private:
  // The target faces a mapped point lies on, [*begin, *end): all faces around it at a vertex.
  void FacesOfPoint(const SurfacePoint& p, const int** begin, const int** end) const;

  const TriangleMesh& source_;
  const TriangleMesh& target_;
  double degenerate_ratio_;
  Eigen::MatrixX3d vertex_normals_;  // #Ṽ×3, the target's (eval/curvature.h VertexNormals)
  VertexFaces faces_of_vertex_;      // the target faces around each vertex, in face order
};

}  // namespace libmatch
