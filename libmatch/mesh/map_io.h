// Correspondence files (DESIGN §2):
//  - surface map:   "# libmatch surface map" header, a counts line
//                   "source_vertices N target_vertices M target_faces K", then N rows "face b0 b1
//                   b2"
//  - vertex map:    one target vertex id per line (0-based; one-based on request)
//  - landmarks:     SHREC'07/BIM ".vts" ("vid x y z", 0-based), FAUST_r ".vts" (one 1-based id per
//                   line), and plain pairs "source_vertex target_vertex" (0-based, '#' comments).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "libmatch/mesh/surface_map.h"

namespace libmatch {

// Writes `map` (one row per source vertex) with %.17g precision, atomically.
void WriteSurfaceMap(const std::string& path, const SurfaceMap& map, int target_vertices,
                     int target_faces);

// Reads a surface map and refuses it (InputError naming the file and line) when its counts differ
// from the meshes it is used with, or a row is malformed (face out of range, negative or
// non-finite barycentrics, sum off 1 by more than 1e-6). Values are kept exactly as written.
SurfaceMap ReadSurfaceMap(const std::string& path, int source_vertices, int target_vertices,
                          int target_faces);

// Either kind of map file, told apart by the surface map's header: a surface map (checked as
// ReadSurfaceMap does) or a vertex map (ReadVertexMap), returned as a SurfaceMap on the target
// (target_faces #F̃×3 on target_vertices vertices).
SurfaceMap ReadAnyMap(const std::string& path, int source_vertices, int target_vertices,
                      const Faces& target_faces, bool one_based = false);

// Vertex-to-vertex maps: `expected_rows` ids in [0, target_vertices).
Eigen::VectorXi ReadVertexMap(const std::string& path, int expected_rows, int target_vertices,
                              bool one_based = false);
void WriteVertexMap(const std::string& path, const Eigen::VectorXi& map);

// SHREC'07 / BIM landmark file: "vid x y z" per line, 0-based ids < num_vertices (the coordinates
// are informative and not checked).
std::vector<int> ReadShrecLandmarks(const std::string& path, int num_vertices);
// FAUST_r correspondence file: one 1-based vertex id per line; returned 0-based.
std::vector<int> ReadFaustVts(const std::string& path, int num_vertices);
// Reads either .vts flavour by looking at the first data line (4 columns → SHREC, 1 → FAUST).
std::vector<int> ReadVts(const std::string& path, int num_vertices);
// Plain landmark pairs: "source_vertex target_vertex" per line, 0-based.
std::vector<std::pair<int, int>> ReadLandmarkPairs(const std::string& path, int source_vertices,
                                                   int target_vertices);

}  // namespace libmatch
