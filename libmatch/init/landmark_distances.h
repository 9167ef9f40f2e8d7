// Distances from every vertex to a few landmark vertices, measured along the mesh edges
// (Dijkstra). Used as landmark-anchored coordinates: a vertex at distances (d_1 … d_L) from the
// landmarks of one mesh should map to a vertex at about the same distances from the partner
// landmarks of the other mesh, which decides between intrinsically symmetric candidates.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// V #V×3 positions, F #F×3 faces, landmarks: L vertex ids. Returns #V×L, column l = edge-path
// distance to landmarks[l] (an upper bound of the geodesic distance, within a few per cent on
// regular meshes). Vertices not connected to a landmark get +∞ in its column.
// Throws InputError on a landmark id outside [0, #V) or a face index out of range.
// The distances are EdgePathDistances (libmatch/mesh/edge_path_distances.h); this is their use
// here.
Eigen::MatrixXd LandmarkEdgeDistances(const Vertices& V, const Faces& F,
                                      const std::vector<int>& landmarks);

}  // namespace libmatch
