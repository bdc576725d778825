// The bendable tip (thesis section 2.3.2, figures 2.10b, 2.11): the tip sits d_o to the side of the
// pen's axis, in a direction fixed to the pen's body, so the cameras alone cannot see where it is; the
// sensor unit's orientation turns the offset into the cameras' frame. The offset is given in the body
// frame of the orientation filter (body z along the pen) by its length and its angle phi about z from
// body x.
//
// Calibration, two ways:
// - the thesis's step: the user draws a horizontal line with the bent tip pointing along it. The line's
//   direction (the straight tips' principal direction, made level, signed by the way the pen went)
//   seen in the body frame through the orientation at each frame is where the tip points: phi is its
//   angle about body z (a circular mean over the frames). d_o is the pen's (a ruler's): the line
//   does not show it.
// - a pivot calibration: the user holds the bent tip on one point and turns and tilts the pen about
//   it. The straight tip the LEDs give then moves on a sphere around that point, and tip_i + R_i (a,
//   b, 0) = pivot for every sample i is linear in (pivot, a, b): least squares gives the pivot, d_o =
//   |(a, b)| and phi = atan2(b, a) at once, with no assumption on how the pen was held.
#pragma once

#include <optional>
#include <vector>

#include "core/math.hpp"

namespace airclay {

struct BentTip {
  double offset_mm = 0;  // d_o
  double angle = 0;      // phi, radians about body z from body x

  // The offset in the body frame: d_o (cos phi, sin phi, 0).
  glm::dvec3 in_body() const;

  // The bent tip from the straight tip (cameras' frame) and the pen's orientation (body to world),
  // with the cameras' frame from the world frame.
  glm::dvec3 apply(const glm::dvec3& tip, const glm::dquat& body_to_world, const glm::dmat3& world_to_camera) const;
};

struct PivotSample {
  glm::dvec3 tip{0.0};              // the straight tip, cameras' frame (mm)
  glm::dquat body_to_world{1, 0, 0, 0};
};

struct BentTipCalibration {
  BentTip tip;
  glm::dvec3 pivot{0.0};   // the point held, cameras' frame
  double rms_residual = 0; // mm: how well one pivot explains the samples
};

// Nothing with fewer than 4 samples or when the pen was not turned enough to tell the offset apart.
std::optional<BentTipCalibration> calibrate_bent_tip(const std::vector<PivotSample>& samples,
                                                     const glm::dmat3& world_to_camera);

struct LineCalibration {
  BentTip tip;
  double line_mm = 0;          // how far the pen went along the line
  double tilt_degrees = 0;     // the line's slope out of the level
  double spread_degrees = 0;   // phi's circular deviation over the frames (how steadily the tip pointed)
};

// The thesis's step on the samples of one drawn line, d_o given. Nothing with fewer than 10 samples,
// a line under 30 mm, or a pen lying along the line (its direction is then not across the pen);
// `tilt_degrees` says whether the line was drawn level (the caller refuses a steep one).
std::optional<LineCalibration> calibrate_bent_tip_along_line(const std::vector<PivotSample>& samples,
                                                             const glm::dmat3& world_to_camera, double offset_mm);

}  // namespace airclay
