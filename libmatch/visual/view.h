// The automatic camera of the pictures: look at a shape along the principal axis that shows its
// largest silhouette, with the data's vertical kept upright on screen. One view for several
// shapes (source and target of a map, the frames of an interpolation), so they read alike.
#pragma once

#include <vector>

#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/visual/raster.h"

namespace libmatch {

// Silhouette area of (V #V×3, F #F×3) projected orthographically along `direction`, measured on a
// `resolution`² grid over the projected bounding square (an estimate within a few percent).
double SilhouetteArea(const Vertices& V, const Faces& F, const Eigen::Vector3d& direction, int resolution = 96);

// `base` (size, margin, background) with direction and up chosen for the shapes together:
//  - candidates are the three principal axes of the shapes' vertices (each shape centred and
//    scaled to unit RMS radius first, so that one does not outweigh the other);
//  - the axis with the largest total silhouette area wins; the camera sits on its side that
//    points along the positive coordinate axis it is closest to (deterministic);
//  - up on screen is world +y, or +z when the camera looks (nearly) along y — the usual
//    vertical of scanned shapes (FAUST: y up, TOSCA: z up).
// Throws InputError when `shapes` is empty or a shape has no faces.
RenderView AutomaticView(const std::vector<const TriangleMesh*>& shapes, const RenderView& base = {});

}  // namespace libmatch
