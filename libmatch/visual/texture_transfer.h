// Texture transfer (paper §6.1): the target's UVs carried to the source through the map,
// (UV_source = P · UV_target), written as a textured OBJ + MTL + PNG that any viewer opens.
#pragma once

#include <Eigen/Core>
#include <string>

#include "libmatch/mesh/surface_map.h"
#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/visual/image.h"

namespace libmatch {

// P: #V rows on the target; target_uv: #Ṽ×2; target_faces: #F̃×3. Returns #V×2.
Eigen::MatrixX2d TransferUV(const SurfaceMap& P, const Eigen::MatrixX2d& target_uv,
                            const Faces& target_faces);

// Writes `obj_path` (V #V×3, F #F×3, one UV per vertex uv #V×2), the material file beside it
// (same stem, .mtl) and the texture (stem + "_texture.png"), each atomically. The OBJ refers to
// the other two by file name only, so the three can be moved together.
void WriteTexturedObj(const std::string& obj_path, const Vertices& V, const Faces& F,
                      const Eigen::MatrixX2d& uv, const Image& texture);

}  // namespace libmatch
