// The automatic camera of the pictures: look at a shape along a principal axis — the thinnest, or
// the one with a clearly larger silhouette — with the data's vertical kept upright on screen. One
// view for several shapes (source and target of a map, the frames of an interpolation), so they
// read alike.
#pragma once

#include <vector>

#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/visual/raster.h"

namespace libmatch {

constexpr double kNearlyAsThin = 1.15;
constexpr double kSilhouetteAdvantage = 1.25;

// Silhouette area of (V #V×3, F #F×3) projected orthographically along `direction`, measured on a
// `resolution`² grid over the projected bounding square (an estimate within a few percent).
double SilhouetteArea(const Vertices& V, const Faces& F, const Eigen::Vector3d& direction,
                      int resolution = 96);

// `base` (size, margin, background) with direction and up chosen for the shapes together:
//  - candidates are the three principal axes of the shapes' vertices (each shape centred and
//    scaled to unit RMS radius first, so that one does not outweigh the other);
//  - the camera looks along the thinnest principal axis (the normal of the texture's projection
//    plane, so the checker reads undistorted) — or along the second thinnest if its spread is
//    within kNearlyAsThin and it is more horizontal (y-up shapes are then seen from the side) —
//    unless a principal axis shows a total silhouette area more than kSilhouetteAdvantage times
//    larger; then along that one;
//  - the camera sits on the axis' side that points along the positive coordinate axis it is
//    closest to (deterministic);
//  - up on screen is world +y, or +z when the camera looks (nearly) along y — the usual
//    vertical of scanned shapes (FAUST: y up, TOSCA: z up).
// Throws InputError when `shapes` is empty or a shape has no faces.
RenderView AutomaticView(const std::vector<const TriangleMesh*>& shapes,
                         const RenderView& base = {});

}  // namespace libmatch
