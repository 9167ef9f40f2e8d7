// Carrying a mesh that lies on the source through a map (paper §6: consistent quadrangulations
// and consistent remeshing of a collection). M is any polygon mesh whose vertices lie on the
// source surface S (or near it: they are snapped to their closest points). Each vertex is located
// on S (face + barycentrics b), carried through P as Σ_k b_k P(v_k) — the map's images of that
// face's corners, blended — and put on the target T at the closest point; faces stay as they are.
// A vertex at a source vertex goes where the map sends that vertex (to round-off).
#pragma once

#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// Stateful form: locates M on S once, then carries it through any number of maps (one source,
// many targets: the consistent remeshing of a collection).
class MeshTransfer {
 public:
  // source: S; mesh_vertices: #M×3 positions of M's vertices. threads: 0 = all cores.
  // Throws InputError on non-finite positions.
  MeshTransfer(const TriangleMesh& source, const Vertices& mesh_vertices, int threads = 0);

  const std::vector<SurfacePoint>& locations() const { return locations_; }  // #M, on S
  double max_snap_distance() const { return max_snap_distance_; }  // largest |vertex − S|

  // M's vertices on T (#M×3) through P (#V_S rows on `target`). Throws InputError when P does
  // not fit S and T.
  Vertices Carry(const SurfaceMap& P, const TriangleMesh& target) const;

 private:
  Faces source_faces_;
  int source_vertices_ = 0;
  std::vector<SurfacePoint> locations_;
  double max_snap_distance_ = 0.0;
  int threads_ = 0;
};

// One-off form of MeshTransfer(source, mesh_vertices).Carry(P, target).
Vertices TransferMeshVertices(const TriangleMesh& source, const Vertices& mesh_vertices,
                              const SurfaceMap& P, const TriangleMesh& target);

}  // namespace libmatch
