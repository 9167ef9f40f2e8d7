// The texture used for texture-transfer pictures (paper §6.1: "a texture with fine details"):
// a checkerboard with thin grid lines whose hue changes across u and brightness across v, so
// stretch, shear, flips and seams of a map are all visible at a glance.
#pragma once

#include "libmatch/visual/image.h"

namespace libmatch {

// size×size pixels, cells×cells checker squares (UV [0,1]² covers the image once).
Image MakeCheckerTexture(int size = 1024, int cells = 24);

// The default number of checker cells for a textured shape of `num_vertices` vertices: finer for
// finer meshes, about one cell per two vertex spacings along the texture's width (24 to 64).
int DefaultCheckerCells(int num_vertices);

// Bilinear lookup at (u, v), repeating outside [0,1) (v = 0 is the image's bottom row). RGB in
// [0,1].
void SampleTexture(const Image& texture, double u, double v, double rgb[3]);

}  // namespace libmatch
