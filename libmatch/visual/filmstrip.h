// A filmstrip: the frames of a shape sequence with one connectivity (an interpolation path),
// left to right in one picture, all from one automatic view and one common framing, so that the
// motion reads as motion. The surface carries the first frame's planar checker texture, which
// moves with the vertices.
#pragma once

#include <string>
#include <vector>

#include "libmatch/mesh/triangle_mesh.h"
#include "libmatch/visual/image.h"
#include "libmatch/visual/raster.h"

namespace libmatch {

struct FilmstripOptions {
  RenderView view;  // pane size and background (direction and framing are chosen here)
  std::vector<std::string> captions;  // one per frame, or empty for none
  int caption_scale = 1;
};

// frames: ≥ 1 positions (#V×3 each) on faces F (#F×3). Throws InputError on size mismatches.
Image RenderFilmstrip(const std::vector<Vertices>& frames, const Faces& F,
                      const FilmstripOptions& options = {});

}  // namespace libmatch
