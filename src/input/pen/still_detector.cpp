#include "input/pen/still_detector.hpp"

namespace airclay {

bool StillDetector::update(const InertialSample& s) {
  accel_.add(s.t, s.accel, options_.window_seconds);
  if (s.t < last_turning_) last_turning_ = -1e300;  // time went back: the window started afresh
  if (glm::length(s.gyro) > options_.max_rate) last_turning_ = s.t;
  still_ = accel_.size() >= 4 && accel_.span() >= 0.75 * options_.window_seconds &&
           accel_.within(options_.k * options_.accel_noise) && last_turning_ < accel_.first_time();
  return still_;
}

}  // namespace airclay
