// A small headless renderer: orthographic z-buffer rasterisation of a triangle mesh with
// per-vertex colours or a texture, smooth two-sided Lambert shading from a head light. No display,
// no GPU, no OpenGL — the result is an Image to write as PNG.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/visual/image.h"

namespace libmatch {

struct RenderView {
  int width = 512, height = 512;  // output size in pixels
  // The camera sits on the unit direction (cos e · sin a, sin e, cos e · cos a) from the object's
  // centre, looking at it, with +y up on screen: azimuth 0, elevation 0 looks down −z.
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  // When non-zero, the camera's direction from the centre instead (need not be unit length), with
  // `up` (made perpendicular to it) pointing up on screen. AutomaticView (view.h) sets both.
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  // Framing: empty, each mesh fills the image on its own projected bounding box; else the box of
  // these points (#P×3) is used, so that several pictures share one scale and place (filmstrips).
  Vertices frame_points;
  double margin = 0.05;  // fraction of the smaller image side left free around the object
  int supersample = 2;   // render at k× resolution and average k×k blocks (anti-aliasing)
  std::array<std::uint8_t, 3> background = {255, 255, 255};
};

// How to colour the surface: per-vertex colours (#V×3 in [0,1]) if given, else a texture looked
// up at per-vertex UVs (#V×2, interpolated linearly inside each face), else uniform light grey.
struct SurfaceColors {
  Eigen::MatrixX3d vertex_colors;
  Eigen::MatrixX2d uv;
  const Image* texture = nullptr;
};

// The camera's orthonormal frame for `view`: eye (unit, from the centre towards the camera),
// right and up on screen.
void ViewFrame(const RenderView& view, Eigen::Vector3d* eye, Eigen::Vector3d* right,
               Eigen::Vector3d* up);

// Draws V (#V×3), F (#F×3) framed so that its projected bounding box is centred and fills the
// image minus the margin. Throws InputError on mismatched sizes or non-finite input.
Image RenderMesh(const Vertices& V, const Faces& F, const SurfaceColors& colors,
                 const RenderView& view = {});

}  // namespace libmatch
