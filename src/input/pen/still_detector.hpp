// Tells from the sensor unit whether the pen is standing still (a zero-velocity detector, as inertial
// navigation uses them for its zero-velocity updates): over the last `window_seconds` every axis of
// the accelerometer varies no more than `k` times its noise and the gyroscope turns slower than
// `max_rate`. While the pen stands still the Kalman filter knows its velocity is zero and averages the
// camera tips for as long as that lasts: this is what the sensors contribute to a still pen
// (section 2.3.1, figure 2.7). A hand-held pen trembles (about 8 Hz): its accelerometer sees it, and
// it is not still.
#pragma once

#include "input/pen/orientation_filter.hpp"
#include "input/pen/windowed_spread.hpp"

namespace airclay {

struct StillOptions {
  double accel_noise = 0.05;  // m/s^2, the accelerometer's noise per sample (pen-tune measures it)
  double k = 3.0;
  double max_rate = 0.1;  // rad/s: above any gyroscope bias, below a slow turn
  double window_seconds = 0.1;
};

class StillDetector {
 public:
  explicit StillDetector(StillOptions options = {}) : options_(options) {}
  // Takes one sample; true when the window up to it is still (false until the window is full).
  bool update(const InertialSample& s);
  bool still() const { return still_; }

 private:
  StillOptions options_;
  WindowedSpread accel_;
  double last_turning_ = -1e300;  // the last sample whose gyroscope rate was above max_rate
  bool still_ = false;
};

}  // namespace airclay
