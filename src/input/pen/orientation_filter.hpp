// The pen's orientation from its sensor unit (thesis section 2.3.1): a complementary filter. The
// gyroscope's rates, integrated, follow quick turns but drift with its bias; the accelerometer (gravity,
// when the pen is not accelerating much) and the magnetometer (north) give an absolute but noisy
// orientation. Each update turns the integrated orientation a fraction `gain` of the way toward the
// absolute one, so the drift is pulled back while the gyroscope keeps the short-term motion.
//
// Frames: the sensor's body frame (as the unit reports) and a world frame with z up, x toward magnetic
// north (projected onto the horizontal), y west. The output maps body vectors to world vectors.
#pragma once

#include <optional>

#include "core/math.hpp"

namespace airclay {

struct InertialSample {
  double t = 0;                       // s
  glm::dvec3 gyro{0.0};               // rad/s, body frame
  glm::dvec3 accel{0.0};              // m/s^2, body frame (specific force: +9.81 up when still)
  glm::dvec3 mag{0.0};                // any unit, body frame
};

class OrientationFilter {
 public:
  explicit OrientationFilter(double gain = 0.02) : gain_(gain) {}

  // Takes one sample; the first with |a| within 5 % of g sets the orientation from gravity and north
  // alone (until then nothing has started).
  void update(const InertialSample& s);
  glm::dquat orientation() const { return q_; }
  bool started() const { return started_; }

  // The orientation gravity and north alone give (nothing when either is too small or they are parallel).
  static std::optional<glm::dquat> absolute(const glm::dvec3& accel, const glm::dvec3& mag);

 private:
  double gain_;
  glm::dquat q_{1, 0, 0, 0};
  double last_t_ = 0;
  bool started_ = false;
};

}  // namespace airclay
