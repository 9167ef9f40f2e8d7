// Euclidean map error: the mean distance between mapped points and their true images, divided by
// √(area of the target). It is a lower bound of the geodesic error and needs no geodesic solve,
// which makes it the measure of tests and initializer benchmarks.
#pragma once

#include <vector>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// P      #V_s map source → target (points on `target`)
// truth  #V_s×3 true image of every source vertex (positions on or near `target`)
double MeanEuclideanError(const SurfaceMap& P, const TriangleMesh& target, const Vertices& truth);

// The same over ground-truth pairs only: source vertex source_vertices[k] ↦ target vertex
// target_vertices[k] (0-based, equal lengths, at least one pair).
// Both throw InputError on mismatched sizes or no points.
double MeanEuclideanError(const SurfaceMap& P, const TriangleMesh& target,
                          const std::vector<int>& source_vertices,
                          const std::vector<int>& target_vertices);

}  // namespace libmatch
