// The tip's acceleration as the cameras see it: a cubic fitted by least squares to the camera tips of
// the last quarter of a second, its second derivative at the time asked. The orientation filter takes
// it off the accelerometer so that what is left is gravity: a pen turning about its bent tip swings
// the straight tip (where the rig's sensor unit is) at 0.28 m/s^2 RMS, up to 0.8, which tilted the
// filter's gravity by tens of mrad and misplaced every turn the axis carry makes. A cubic, not a
// quadratic: a quadratic's one acceleration per window lags a turning pen's (on the rig's pivot, true
// tips: 0.3 s quadratic 210 mm/s^2 RMS off, 0.2 s cubic 57). Asked in the window's middle rather than
// at its newest frame it is far better (rendered tips: 21 mm/s^2 RMS off 0.1 s back, 115 at the
// newest), so the filter takes its gravity 0.1 s back. It is a low pass: a tremor's 8 Hz stays in the
// accelerometer, zero mean, for the filter's quiet test.
#pragma once

#include <deque>
#include <optional>
#include <utility>

#include "core/math.hpp"

namespace airclay {

class CameraAcceleration {
 public:
  // A frame's tip (mm, cameras' frame) at time t; frames older than `window_seconds` before it drop out
  // (time going back starts afresh).
  void add(double t, const glm::dvec3& tip);
  void clear() { tips_.clear(), fitted_ = false; }
  // The acceleration (mm/s^2, cameras' frame) at time t: nothing with fewer than `min_frames` in the
  // window, the window spanning less than half its length, t before the window, or its last frame more
  // than `max_age` seconds before t (the cameras stopped: the hand may be doing anything). The cubic is
  // fitted once per frame, in add(): the sensor unit asks four times as often as the cameras add.
  std::optional<glm::dvec3> at(double t) const;

  double window_seconds = 0.25, max_age = 0.1;
  std::size_t min_frames = 6;

 private:
  std::deque<std::pair<double, glm::dvec3>> tips_;
  // The fit over tips_: its time origin and span, and the cubic's s^2 and s^3 coefficients (mm).
  void fit();
  bool fitted_ = false;
  double t0_ = 0, span_ = 0;
  glm::dvec3 c2_{0.0}, c3_{0.0};
};

}  // namespace airclay
