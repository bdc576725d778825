#include "input/pen/sensor_gate.hpp"

#include <cmath>

namespace airclay {
namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
double largest(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

}  // namespace

bool SensorGate::admit(const InertialSample& s) {
  const bool sane = std::isfinite(s.t) && finite(s.gyro) && finite(s.accel) && finite(s.mag) && (!last_ || s.t > last_->t) &&
                    largest(s.gyro) < 0.99 * limits_.gyro_range && largest(s.accel) < 0.99 * limits_.accel_range;
  if (!sane) {
    ++dropped_;
    return false;
  }
  // A jump from the last sample: dropped, unless the samples after it stay there (a real change of
  // motion, or a gap): the third in a row is taken as the new level.
  if (last_ && s.t - last_->t < limits_.gap_seconds &&
      (largest(s.gyro - last_->gyro) > limits_.gyro_jump || largest(s.accel - last_->accel) > limits_.accel_jump) &&
      ++jumps_in_a_row_ < 3) {
    ++dropped_;
    return false;
  }
  jumps_in_a_row_ = 0;
  last_ = s;
  return true;
}

}  // namespace airclay
