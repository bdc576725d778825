// The sensor unit's samples checked before the filters see them: a sample that is not finite, that
// goes back in time, that sits at the sensor's range (a saturated axis: the true value is anything
// beyond it) or that jumps from the last kept one further than a hand can turn or accelerate in one
// sample's time is dropped. One saturated sample (2000 deg/s, 16 g) turned the orientation by up to 22
// degrees and the tip by 1.9 mm; values of 1e308 broke every later sample.
#pragma once

#include <cstddef>
#include <optional>

#include "input/pen/orientation_filter.hpp"

namespace airclay {

struct SensorLimits {
  double gyro_range = 34.9;    // rad/s on each axis (2000 deg/s): at 99 % of it an axis is saturated
  double accel_range = 156.9;  // m/s^2 on each axis (16 g)
  double gyro_jump = 15.0;     // rad/s between consecutive samples (a hand's turn changes far less)
  double accel_jump = 60.0;    // m/s^2 between consecutive samples
  double gap_seconds = 0.1;    // after a gap this long the next sample is not compared with the last
};

class SensorGate {
 public:
  explicit SensorGate(SensorLimits limits = {}) : limits_(limits) {}
  // Whether the filters may take the sample.
  bool admit(const InertialSample& s);
  std::size_t dropped() const { return dropped_; }

 private:
  SensorLimits limits_;
  std::optional<InertialSample> last_;  // the last admitted sample
  std::size_t dropped_ = 0;
  int jumps_in_a_row_ = 0;
};

}  // namespace airclay
