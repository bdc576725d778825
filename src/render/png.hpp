// Image files for headless renders and golden images (stb): PNG, and JPEG for renders. Pixels are
// 8-bit RGBA, rows top to bottom.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace airclay {

struct RgbaImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;  // width * height * 4
  const uint8_t* at(uint32_t x, uint32_t y) const { return &pixels[(size_t(y) * width + x) * 4]; }
};

// Writes through a temporary file and a rename. Throws InputError on failure.
void write_png(const RgbaImage& image, const std::filesystem::path& path);

enum class ImageFormat { Png, Jpeg };
// The format the path's extension names (.png, .jpg, .jpeg, any case); throws UsageError for any other,
// so that `-o x.bmp` is refused before anything is rendered instead of writing PNG bytes under that name.
ImageFormat image_format_from_path(const std::filesystem::path& path);
// Writes the image in the format its extension names (JPEG: quality 92, alpha dropped), atomically.
void write_image(const RgbaImage& image, const std::filesystem::path& path);
// Throws InputError if the file is missing or not a PNG.
RgbaImage read_png(const std::filesystem::path& path);

}  // namespace airclay
