// Text in images: captions for the picture panels, drawn with a tiny public-domain stroke font
// (stb_easy_font), no font files or libraries needed.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "libmatch/visual/image.h"

namespace libmatch {

// Size in pixels of `text` drawn at `scale` (each font pixel becomes scale × scale). Characters
// outside printable ASCII are drawn as '?'.
std::array<int, 2> TextSize(const std::string& text, int scale = 2);

// Draws `text` with its top-left corner at (x, y); pixels outside the image are clipped.
void DrawText(Image* image, int x, int y, const std::string& text, int scale = 2,
              std::array<std::uint8_t, 3> color = {0, 0, 0});

}  // namespace libmatch
