#include "render/image_compare.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

namespace airclay::test {

ImageDifference compare_images(const RgbaImage& a, const RgbaImage& b) {
  ImageDifference d;
  d.same_size = a.width == b.width && a.height == b.height;
  if (!d.same_size) return d;
  size_t differing = 0;
  double total = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c]));
      worst = std::max(worst, diff);
      total += diff;
    }
    if (worst > kChannelTolerance) ++differing;
  }
  const double pixels = double(a.width) * a.height;
  d.differing_fraction = differing / pixels;
  d.mean_difference = total / (pixels * 3);
  return d;
}

int srgb8(float linear) {
  const double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return int(std::lround(s * 255));
}

std::string check_golden(const RgbaImage& image, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path out_dir = fs::path(AIRCLAY_TEST_OUTPUT) / "render";
  fs::create_directories(out_dir);
  write_png(image, out_dir / (name + ".png"));
  const fs::path golden = fs::path(AIRCLAY_GOLDEN_DIR) / (name + ".png");
  const char* bless = std::getenv("AIRCLAY_BLESS");
  if (bless && std::string(bless) == "1") {
    write_png(image, golden);
    return "";
  }
  if (!fs::exists(golden)) return "no golden " + golden.string() + " (bless with AIRCLAY_BLESS=1)";
  const RgbaImage expected = read_png(golden);
  const ImageDifference d = compare_images(image, expected);
  if (d.matches()) return "";
  if (d.same_size) {
    RgbaImage diff = image;
    for (size_t i = 0; i < diff.pixels.size(); i += 4)
      for (int c = 0; c < 3; ++c)
        diff.pixels[i + c] = uint8_t(std::min(255, 4 * std::abs(int(image.pixels[i + c]) - int(expected.pixels[i + c]))));
    write_png(diff, out_dir / (name + ".diff.png"));
  }
  std::ostringstream msg;
  msg << name << " differs from its golden: " << d.differing_fraction * 100 << " % of pixels (limit "
      << kMaxDifferingFraction * 100 << " %), mean difference " << d.mean_difference << " (limit " << kMaxMeanDifference
      << "); see " << (out_dir / name).string() << ".png";
  return msg.str();
}

}  // namespace airclay::test
