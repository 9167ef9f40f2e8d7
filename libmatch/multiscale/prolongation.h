// Moving a matching state between two levels of a hierarchy (libmatch/multiscale/mesh_hierarchy.h).
//
// Prolongation (coarse → finer), each finer vertex through its closest point on the coarse mesh:
//   positions: y_i = Σ_j b_j Y_c[F_c(t, j)]            (t, b: the finer vertex i on the coarse
//   mesh) maps:      finer source vertex i → its point on the coarse source → through the coarse
//   map to
//              Σ_j b_j (P_c X̃_c)[F_c(t, j)], a point on (the triangles of) the coarse target → the
//              exact closest point of that on the finer target (Projector).
// Restriction (finer → coarse) of a map, for the initial maps: coarse source vertex c sits on a
// finer vertex v; its image P(v) is located on the coarse target by exact closest point.
#pragma once

#include "libmatch/multiscale/mesh_hierarchy.h"

namespace libmatch {

// Y_coarse  #Vc×3 positions per vertex of level.mesh → #V_finer×3.
Vertices ProlongPositions(const MeshLevel& level, const Vertices& Y_coarse);

// P_coarse  #Vc rows (source_level.mesh vertices) on faces of coarse_target → #V_finer rows on
// faces of finer_target. coarse_target must be the level of the target hierarchy below
// finer_target.
SurfaceMap ProlongMap(const MeshLevel& source_level, const TriangleMesh& coarse_target,
                      const TriangleMesh& finer_target, const SurfaceMap& P_coarse,
                      int threads = 0);

// P_finer  rows on faces of finer_target, one per finer source vertex → one row per coarse source
// vertex on faces of coarse_target; finer_ids  #Vc: the finer vertex each coarse source vertex sits
// on (MeshLevel::finer_vertex, or full_vertex with the full meshes as the finer level).
SurfaceMap RestrictMap(const Eigen::VectorXi& finer_ids, const TriangleMesh& finer_target,
                       const TriangleMesh& coarse_target, const SurfaceMap& P_finer,
                       int threads = 0);

}  // namespace libmatch
