#include "libmatch/visual/text.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace libmatch {
namespace {

// stb_easy_font indexes a table by character − 32, so keep to printable ASCII.
std::string Printable(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (c != '\n' && (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126))
      c = '?';
  return out;
}

}  // namespace

std::array<int, 2> TextSize(const std::string& text, int scale) {
  std::string t = Printable(text);
  if (t.empty()) return {0, 0};
  return {scale * stb_easy_font_width(t.data()), scale * stb_easy_font_height(t.data())};
}

void DrawText(Image* image, int x, int y, const std::string& text, int scale,
              std::array<std::uint8_t, 3> color) {
  std::string t = Printable(text);
  if (t.empty()) return;
  // 4 vertices per quad of 16 bytes each (x, y, z floats + RGBA); ~270 bytes per character.
  std::vector<char> buffer(400 * t.size() + 1024);
  const int quads =
      stb_easy_font_print(0, 0, t.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
  const float* v = reinterpret_cast<const float*>(buffer.data());
  for (int q = 0; q < quads; ++q) {
    // Each quad is an axis-aligned rectangle: its corners 0 and 2 are opposite.
    const float* a = v + 16 * q;  // 4 vertices × 16 bytes per quad
    const float* c = a + 8;
    const int x0 = x + static_cast<int>(std::lround(scale * std::min(a[0], c[0])));
    const int x1 = x + static_cast<int>(std::lround(scale * std::max(a[0], c[0])));
    const int y0 = y + static_cast<int>(std::lround(scale * std::min(a[1], c[1])));
    const int y1 = y + static_cast<int>(std::lround(scale * std::max(a[1], c[1])));
    for (int py = std::max(0, y0); py < std::min(image->height, y1); ++py)
      for (int px = std::max(0, x0); px < std::min(image->width, x1); ++px)
        std::copy(color.begin(), color.end(), image->at(px, py));
  }
}

}  // namespace libmatch
