// Distances along mesh edges (Dijkstra): an upper bound of the geodesic distance, within a few per
// cent on regular meshes. Used to cut parts around a vertex (submesh.h) and as landmark-anchored
// coordinates for the spectral initializer (init/landmark_distances.h).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// V #V×3 positions, F #F×3 faces, sources: S vertex ids. Returns #V×S: column s holds the
// edge-path distance of every vertex to sources[s], +∞ where unreachable. Throws InputError on a
// source id outside [0, #V).
Eigen::MatrixXd EdgePathDistances(const Vertices& V, const Faces& F,
                                  const std::vector<int>& sources);

}  // namespace libmatch
