// Texture coordinates of a mesh from a planar projection (paper §6.1: "we compute the texture
// coordinates of the target shape by projecting X̃ on a plane").
#pragma once

#include <Eigen/Core>

#include "libmatch/mesh/triangle_mesh.h"

namespace libmatch {

struct PlanarProjection {
  // The plane: −1 chooses the two principal axes of the vertex cloud (PCA, largest spread);
  // 0, 1, 2 drop that coordinate axis (2 = project on the xy plane).
  int drop_axis = -1;
  // UV units: the larger extent of the projection spans [0, repeats]; the texture repeats.
  double repeats = 1.0;
  // When non-zero (overrides drop_axis): the plane perpendicular to this direction, with u along
  // up × normal and v along `up` made perpendicular — the screen of a camera looking along
  // normal, so that a picture from there shows the texture undistorted.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
};

// UV per vertex (#V×2): projected, shifted to start at 0 and uniformly scaled (no stretch
// between u and v). Deterministic: PCA axes have a fixed sign (largest component positive).
Eigen::MatrixX2d PlanarProjectionUV(const Vertices& V, const PlanarProjection& projection = {});

}  // namespace libmatch
