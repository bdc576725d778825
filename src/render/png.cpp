#include "render/png.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace airclay {

void write_png(const RgbaImage& image, const std::filesystem::path& path) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    return stbi_write_png(tmp.c_str(), int(image.width), int(image.height), 4, image.pixels.data(),
                          int(image.width * 4)) != 0;
  });
}

RgbaImage read_png(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw InputError(path.string() + ": cannot read PNG (" + stbi_failure_reason() + ")");
  RgbaImage image{uint32_t(w), uint32_t(h), std::vector<uint8_t>(data, data + size_t(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

}  // namespace airclay
