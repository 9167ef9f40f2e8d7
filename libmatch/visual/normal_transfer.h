// Normal transfer (paper §6.1): the target's vertex normals shown as colours (RGB = the normal's
// x, y, z mapped from [−1, 1] to [0, 1]) and carried to the source through the map; written as a
// PLY with per-vertex colours.
#pragma once

#include <Eigen/Core>
#include <string>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

// (n + 1) / 2 per row: normals #V×3 (unit) → colours #V×3 in [0, 1].
Eigen::MatrixX3d NormalColors(const Eigen::MatrixX3d& normals);

// The colours of the target's unit vertex normals pulled back through P: #V×3 (source vertices).
Eigen::MatrixX3d TransferNormalColors(const SurfaceMap& P, const TriangleMesh& target);

// ASCII PLY with vertex positions (V #V×3), faces (F #F×3) and colours (#V×3 in
// [0,1], clamped, written as uchar red/green/blue). Written atomically.
void WriteColoredPly(const std::string& path, const Vertices& V, const Faces& F,
                     const Eigen::MatrixX3d& colors);

}  // namespace libmatch
