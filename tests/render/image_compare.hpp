// Comparing a render with its golden PNG. The metric: a pixel differs when any channel is off by more
// than kChannelTolerance (of 255); a render matches when at most kMaxDifferingFraction of its pixels
// differ and the mean absolute channel difference is at most kMaxMeanDifference. This absorbs
// rasterisation jitter at edges across lavapipe builds while catching any change of shape or colour.
#pragma once

#include <filesystem>
#include <string>

#include "render/png.hpp"

namespace airclay::test {

inline constexpr int kChannelTolerance = 24;
inline constexpr double kMaxDifferingFraction = 0.005;
inline constexpr double kMaxMeanDifference = 1.5;

struct ImageDifference {
  double differing_fraction = 1;
  double mean_difference = 255;
  bool same_size = false;
  bool matches() const {
    return same_size && differing_fraction <= kMaxDifferingFraction && mean_difference <= kMaxMeanDifference;
  }
};

ImageDifference compare_images(const RgbaImage& a, const RgbaImage& b);

// The 8-bit sRGB encoding of a linear channel value, as an SRGB render target stores it.
int srgb8(float linear);

// Compares image with tests/golden/<name>.png. With AIRCLAY_BLESS=1 in the environment the golden is
// (re)written instead. The render is always saved to the test output folder for inspection, and on a
// mismatch a difference image beside it. Returns a description of the failure, empty on success.
std::string check_golden(const RgbaImage& image, const std::string& name);

}  // namespace airclay::test
