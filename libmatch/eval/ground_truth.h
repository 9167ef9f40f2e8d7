// Ground-truth correspondences for evaluating a map source → target: pairs (source vertex i,
// target surface point), dense (every vertex, FAUST) or sparse (landmarks, SHREC'07), optionally
// with the left/right mirrored target point of each pair (FAUST .sym.vts) so that a map that
// swapped the sides shows up.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct GroundTruth {
  Eigen::VectorXi source_vertices;                    // #pairs, 0-based source vertex ids
  std::vector<SurfacePoint> target_points;            // #pairs, true image of source_vertices(k)
  std::vector<SurfacePoint> symmetric_target_points;  // empty, or #pairs: mirrored image

  int size() const { return static_cast<int>(source_vertices.size()); }
  bool has_symmetric() const { return !symmetric_target_points.empty(); }

  // Throws InputError naming the first bad pair (vertex or face out of range, bad barycentrics,
  // size mismatch).
  void Check(int num_source_vertices, int num_target_faces) const;
};

// Pairs (source_vertices(k), target_vertices(k)), all 0-based (#pairs each). `target_faces`
// (#F̃×3) locates each target vertex on a face. symmetric_target_vertices: optional, #pairs.
// This covers FAUST_r .vts files (line k ↔ line k, after subtracting the 1-based offset) and
// SHREC'07 landmarks (after dropping the lines used by the initializer).
GroundTruth GroundTruthFromVertexPairs(const Eigen::VectorXi& source_vertices,
                                       const Eigen::VectorXi& target_vertices,
                                       const Faces& target_faces,
                                       const Eigen::VectorXi* symmetric_target_vertices = nullptr);

// A dense vertex-to-vertex ground truth: source vertex i ↦ target vertex v2v(i) (#V).
GroundTruth GroundTruthFromVertexMap(const Eigen::VectorXi& v2v, const Faces& target_faces);

// If `p` sits on a vertex of its face (one barycentric weight ≥ 1 − tolerance), that vertex's id
// (a row of F, #F×3); otherwise −1.
int VertexOfSurfacePoint(const SurfacePoint& p, const Faces& F, double tolerance = 1e-12);

}  // namespace libmatch
