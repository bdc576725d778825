#include "render/png.hpp"

#include <cctype>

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

ImageFormat image_format_from_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
  throw UsageError(path.string() + ": unknown image format '" + ext + "' (expected .png, .jpg or .jpeg)");
}

void write_image(const RgbaImage& image, const std::filesystem::path& path) {
  if (image_format_from_path(path) == ImageFormat::Png) return write_png(image, path);
  std::vector<uint8_t> rgb(std::size_t(image.width) * image.height * 3);
  for (std::size_t i = 0, n = std::size_t(image.width) * image.height; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = image.pixels[i * 4 + c];
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    return stbi_write_jpg(tmp.c_str(), int(image.width), int(image.height), 3, rgb.data(), 92) != 0;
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
