// A synthetic stereo rig with ground truth: the two infrared frames a pen at a known pose gives through
// known cameras, so the tracking chain's accuracy is measured, not guessed. Each visible LED is a
// Gaussian spot whose size shrinks with its distance from the camera; the sensor adds grey-level noise;
// LEDs can be occluded one by one, and an LED outside a frame is simply not in it. A room's clutter
// (lamps, glints; a blinking source is one the caller adds every other frame) comes in the options.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <optional>
#include <random>
#include <vector>

#include "input/pen/pen_tip.hpp"
#include "input/pen/stereo_cameras.hpp"

namespace airclay {

struct PenPose {
  glm::dvec3 tip{0, 0, 500};     // mm, camera 1's frame
  glm::dvec3 axis{0, -1, 0};     // unit, from the tip toward the LEDs (a pen held upright: LEDs above,
                                 // and the camera's y axis points down)
  std::array<bool, 4> lit{true, true, true, true};  // false: that LED is occluded
  std::array<bool, 4> half_covered{};                // true: that LED's right half is hidden (a finger's edge)
  // The pen's body frame (z along the pen, as the sensor unit's) in the world, when the path turns the
  // pen; otherwise body x is level (what synthetic_inertial takes for a pen that does not turn).
  std::optional<glm::dquat> body_to_world;
};

// A room's other infrared light: a lamp or any bright thing both cameras see (a point in camera 1's
// frame, mm), or a glint that only one camera sees (a reflection off a shiny surface seen from one side).
struct AmbientSpot {
  glm::dvec3 position{0.0};
  double radius_mm = 6;  // as an LED's: the spot's standard deviation at its depth
  double peak = 250;
};
struct Glint {
  int camera = 0;
  cv::Point2d centre;
  double sigma_px = 1.5;
  double peak = 250;
};

struct RigOptions {
  double led_radius_mm = 2.5;  // the spot's standard deviation is this many mm seen at the LED's depth
  double peak = 250;           // grey level at a spot's centre
  double noise_sigma = 2.0;    // sensor noise, grey levels
  std::vector<AmbientSpot> ambient;
  std::vector<Glint> glints;
};

struct FramePair {
  cv::Mat left, right;  // 8-bit grey
  // When each camera exposed (s, one clock): cameras that are not synchronised expose apart, and a
  // moving pen is somewhere else for each. Equal (both 0 when unknown): one instant.
  double t_left = 0, t_right = 0;
  double t() const { return 0.5 * (t_left + t_right); }  // the pair's time: what the tracker's tip is at
};

// A room's lights for the rig's tests and reports: n lamps of 8 mm spread across both cameras' views
// 1.2-2.1 m away, and n glints (alternately in each camera) across the lower frame.
std::vector<AmbientSpot> room_lamps(int n);
std::vector<Glint> room_glints(int n);

// The frames of one pose; `rng` draws the sensor noise.
FramePair render_pen_frames(const StereoCameras& cameras, const PenGeometry& pen, const PenPose& pose,
                            const RigOptions& options, std::mt19937& rng);
// Each camera's frame of its own pose (cameras exposing at different times).
FramePair render_pen_frames(const StereoCameras& cameras, const PenGeometry& pen, const PenPose& left_pose,
                            const PenPose& right_pose, const RigOptions& options, std::mt19937& rng);

}  // namespace airclay
