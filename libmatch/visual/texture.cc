#include "libmatch/visual/texture.h"

#include <algorithm>
#include <cmath>

#include "libmatch/util/error.h"

namespace libmatch {

Image MakeCheckerTexture(int size, int cells) {
  if (size < 8 || cells < 1 || cells > size / 4)
    throw InputError("checker texture: need size ≥ 8 and 1 ≤ cells ≤ size/4");
  Image image(size, size);
  const int cell = std::max(1, size / cells);
  const int line = std::max(1, cell / 16);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double u = (x + 0.5) / size, v = 1.0 - (y + 0.5) / size;
      // Hue from red (u = 0) through green to blue (u = 1); brightness rises with v.
      const double r = std::clamp(1.0 - 2.0 * u, 0.0, 1.0), b = std::clamp(2.0 * u - 1.0, 0.0, 1.0);
      const double g = 1.0 - r - b;
      const bool dark = ((x / cell) + (y / cell)) % 2 == 1;
      const double light = (dark ? 0.55 : 1.0) * (0.7 + 0.3 * v);
      const bool on_line = x % cell < line || y % cell < line;
      std::uint8_t* p = image.at(x, y);
      if (on_line) {
        p[0] = p[1] = p[2] = 20;
        continue;
      }
      const double rgb[3] = {0.25 + 0.75 * r, 0.25 + 0.75 * g, 0.25 + 0.75 * b};
      for (int c = 0; c < 3; ++c)
        p[c] = static_cast<std::uint8_t>(std::lround(255.0 * light * rgb[c]));
    }
  return image;
}

int DefaultCheckerCells(int num_vertices) {
  return std::clamp(static_cast<int>(std::lround(0.5 * std::sqrt(std::max(num_vertices, 0)))), 24,
                    64);
}

void SampleTexture(const Image& texture, double u, double v, double rgb[3]) {
  const double fx = (u - std::floor(u)) * texture.width - 0.5;
  const double fy = (1.0 - (v - std::floor(v))) * texture.height - 0.5;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const double tx = fx - x0, ty = fy - y0;
  auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
  for (int c = 0; c < 3; ++c) rgb[c] = 0.0;
  for (int dy = 0; dy <= 1; ++dy)
    for (int dx = 0; dx <= 1; ++dx) {
      const double w = (dx ? tx : 1.0 - tx) * (dy ? ty : 1.0 - ty);
      const std::uint8_t* p =
          texture.at(wrap(x0 + dx, texture.width), wrap(y0 + dy, texture.height));
      for (int c = 0; c < 3; ++c) rgb[c] += w * p[c] / 255.0;
    }
}

}  // namespace libmatch
