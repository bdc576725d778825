// The SmartPen's tip from its visible infrared LEDs (thesis section 2.3.2, equations 2.5-2.7). Four
// collinear LEDs at known, all different spacings (figure 2.9: d1 = 32 mm from the tip to LED 1, then
// 22.5, 42.5 and 62.5 mm between neighbours), so any two or more visible LEDs fix the pen's axis and
// tell which LEDs they are. The centroid of the visible LEDs along the pen (2.5, from the cumulative
// distances) and in space (2.6), the least-squares direction of the visible LEDs, and the tip at the
// known distance before LED 1 along it (2.7). An extended tip (d1 set per session) moves the tip
// further along the axis; the bent tip's sideways offset needs the sensor unit's yaw (not here).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/math.hpp"

namespace airclay {

struct PenGeometry {
  // d1 (tip to LED 1), d2, d3, d4 (between contiguous LEDs), mm.
  std::array<double, 4> spacing{32.0, 22.5, 42.5, 62.5};
  double tip_extension = 0;  // mm added to d1 by an extended tip (section 2.3.2, figure 2.10a)

  // l_i: LED i's distance from LED 1 along the pen (0 for LED 1).
  double cumulative(int led) const;
  // LED i's position on a pen whose tip is at `tip`, pointing from the tip toward the LEDs along `axis`.
  glm::dvec3 led_position(int led, const glm::dvec3& tip, const glm::dvec3& axis) const;
};

// One triangulated LED: its index (0-3, LED 1 nearest the tip) and position (mm, camera space).
struct VisibleLed {
  int led = 0;
  glm::dvec3 position{0.0};
};

struct TipEstimate {
  glm::dvec3 tip{0.0};
  glm::dvec3 axis{0.0};      // unit, from the tip toward LED 4
  std::array<bool, 4> visible{};  // the occlusion quadruplet (delta_1 ... delta_4)
  double rms_line_distance = 0;   // how far the LEDs lie from the fitted axis (mm): a quality cue
  // What the tip was made of (2.7: tip = centroid - axis * lever): a better axis gives a better tip.
  glm::dvec3 centroid{0.0};  // C', the visible LEDs' mean position
  double lever_mm = 0;       // C + d1 + extension
  double spread_mm2 = 0;     // sum (l_i - C)^2: the axis's variance is the LEDs' over this
  double scale = 1;          // |v| of the fitted line: mm between the points per mm of the LEDs' spacing
  // LEDs seen but left out of the estimate: their blob merged with another light or partly covered
  // (its area off the others'), so its centre is off (the pen's video chain sets it).
  std::array<bool, 4> partial{};
  // Cameras that exposed apart: the LEDs were aligned to the pair's time with `assumed_velocity` (mm/s,
  // their mean), and the tip is off by exposure_skew * (v - assumed_velocity) for the pen's true
  // velocity v (mm per mm/s; zero when the cameras exposed together). What the Kalman filter, which
  // knows v better, corrects.
  glm::dmat3 exposure_skew{0.0};
  glm::dvec3 assumed_velocity{0.0};
};

// The tip from two or more identified LEDs (2.5-2.7); nothing with fewer than two.
std::optional<TipEstimate> estimate_tip(const std::vector<VisibleLed>& leds, const PenGeometry& pen);

}  // namespace airclay
