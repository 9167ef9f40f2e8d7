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

// Draws V (#V×3), F (#F×3) framed so that its projected bounding box is centred and fills the
// image minus the margin. Throws InputError on mismatched sizes or non-finite input.
Image RenderMesh(const Vertices& V, const Faces& F, const SurfaceColors& colors, const RenderView& view = {});

}  // namespace libmatch
