// A coarse-to-fine hierarchy of one mesh for multiscale matching: each coarser level is an
// edge-collapse simplification of the next finer one (libmatch/multiscale/edge_collapse.h), so its
// vertices are a subset of the finer vertices and lie on the finer surface, and genus and boundary
// loops are those of the input. Landmark vertices are kept through every level (never collapsed
// away, not moved).
#pragma once

#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/multiscale/edge_collapse.h"

namespace libmatch {

// One level of a hierarchy and its relation to the next finer level.
struct MeshLevel {
  TriangleMesh mesh;
  // #Vc: the vertex of the next finer level each vertex of this level sits on.
  Eigen::VectorXi finer_vertex;
  // #Vc: the same in the full-resolution mesh.
  Eigen::VectorXi full_vertex;
  // #V_finer rows on this level's faces: each finer vertex as its closest point on this level,
  // through which Y, Ỹ, P and Q are prolonged.
  SurfaceMap finer_on_this;
};

// Simplifies `fine` to at most `target_vertices` vertices, keeping the vertices in `keep`.
// finer_vertex and full_vertex are both the ids in `fine`. Deterministic.
MeshLevel SimplifyLevel(const TriangleMesh& fine, int target_vertices, const std::vector<int>& keep,
                        int threads = 0, CollapseCost cost = CollapseCost::kQuadric);

class MeshHierarchy {
 public:
  // vertex_counts: the coarser levels, coarsest first, strictly increasing and below
  // full.num_vertices(); the full mesh is the last level. keep: full-mesh vertex ids (landmarks).
  // Throws InputError for counts out of order or too small.
  MeshHierarchy(const TriangleMesh& full, const std::vector<int>& vertex_counts,
                const std::vector<int>& keep, int threads = 0,
                CollapseCost cost = CollapseCost::kQuadric);

  int num_levels() const { return static_cast<int>(coarse_.size()) + 1; }  // coarse levels + full
  // Level l in [0, num_levels()): 0 is the coarsest, num_levels() − 1 the full mesh.
  const TriangleMesh& mesh(int level) const;
  // Coarse level l < num_levels() − 1 with its relation to level l + 1.
  const MeshLevel& coarse(int level) const { return coarse_.at(level); }
  // Ids in level `level` of the full-mesh vertices `full_ids` (each must survive to that level).
  std::vector<int> LevelVertices(int level, const std::vector<int>& full_ids) const;

 private:
  const TriangleMesh* full_;
  std::vector<MeshLevel> coarse_;  // coarsest first
};

}  // namespace libmatch
