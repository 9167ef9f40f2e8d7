#include "libmatch/visual/image.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include <string>

#include "libmatch/eval/output_file.h"
#include "libmatch/util/error.h"

namespace libmatch {

Image::Image(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b)
    : width(w), height(h), rgb(3 * static_cast<size_t>(w) * h) {
  for (size_t i = 0; i < rgb.size(); i += 3) rgb[i] = r, rgb[i + 1] = g, rgb[i + 2] = b;
}

void WritePng(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<size_t>(image.width) * image.height)
    throw InputError("cannot write " + path + ": the image is empty or its size is inconsistent");
  std::string bytes;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, 3, image.rgb.data(),
                              3 * image.width))
    throw InputError("cannot encode " + path + " as PNG");
  WriteOutputFile(path, bytes);
}

Image ReadPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
  if (!data) throw InputError("cannot read PNG " + path + ": " + stbi_failure_reason());
  Image image;
  image.width = w;
  image.height = h;
  image.rgb.assign(data, data + 3 * static_cast<size_t>(w) * h);
  stbi_image_free(data);
  return image;
}

}  // namespace libmatch
