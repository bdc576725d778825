// A synthetic stereo rig with ground truth: the two infrared frames a pen at a known pose gives through
// known cameras, so the tracking chain's accuracy is measured, not guessed. Each visible LED is a
// Gaussian spot whose size shrinks with its distance from the camera; the sensor adds grey-level noise;
// LEDs can be occluded one by one, and an LED outside a frame is simply not in it.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <optional>
#include <random>

#include "input/pen/pen_tip.hpp"
#include "input/pen/stereo_cameras.hpp"

namespace airclay {

struct PenPose {
  glm::dvec3 tip{0, 0, 500};     // mm, camera 1's frame
  glm::dvec3 axis{0, -1, 0};     // unit, from the tip toward the LEDs (a pen held upright: LEDs above,
                                 // and the camera's y axis points down)
  std::array<bool, 4> lit{true, true, true, true};  // false: that LED is occluded
  // The pen's body frame (z along the pen, as the sensor unit's) in the world, when the path turns the
  // pen; otherwise body x is level (what synthetic_inertial takes for a pen that does not turn).
  std::optional<glm::dquat> body_to_world;
};

struct RigOptions {
  double led_radius_mm = 2.5;  // the spot's standard deviation is this many mm seen at the LED's depth
  double peak = 250;           // grey level at a spot's centre
  double noise_sigma = 2.0;    // sensor noise, grey levels
};

struct FramePair {
  cv::Mat left, right;  // 8-bit grey
};

// The frames of one pose; `rng` draws the sensor noise.
FramePair render_pen_frames(const StereoCameras& cameras, const PenGeometry& pen, const PenPose& pose,
                            const RigOptions& options, std::mt19937& rng);

}  // namespace airclay
