// An 8-bit RGB image in memory and its PNG file (libstb's writer, no display or GPU needed).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace libmatch {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // height × width × 3, row 0 at the top

  Image() = default;
  Image(int w, int h, std::uint8_t r = 255, std::uint8_t g = 255, std::uint8_t b = 255);
  std::uint8_t* at(int x, int y) { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
  const std::uint8_t* at(int x, int y) const {
    return &rgb[3 * (static_cast<size_t>(y) * width + x)];
  }
};

// Encodes `image` as PNG and writes it atomically (temporary name, then rename). Throws
// InputError when the image is empty or the file cannot be written.
void WritePng(const std::string& path, const Image& image);

// Decodes a PNG written by WritePng (or any 8-bit RGB/RGBA/grey PNG) — for tests and tools.
Image ReadPng(const std::string& path);

}  // namespace libmatch
