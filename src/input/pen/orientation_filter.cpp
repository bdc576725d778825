#include "input/pen/orientation_filter.hpp"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace airclay {

std::optional<glm::dquat> OrientationFilter::absolute(const glm::dvec3& accel, const glm::dvec3& mag) {
  // TRIAD: up is the specific force's direction, north the magnetic field's horizontal part.
  if (glm::length(accel) < 1e-6 || glm::length(mag) < 1e-12) return std::nullopt;
  const glm::dvec3 up = glm::normalize(accel);
  glm::dvec3 north = mag - glm::dot(mag, up) * up;
  if (glm::length(north) < 1e-6 * glm::length(mag)) return std::nullopt;
  north = glm::normalize(north);
  const glm::dvec3 west = glm::cross(up, north);
  // The rows of the body-to-world rotation are the world axes seen in the body frame.
  const glm::dmat3 world_to_body(north, west, up);  // columns: world x, y, z in body coordinates
  return glm::normalize(glm::quat_cast(glm::transpose(world_to_body)));
}

double OrientationFilter::gyro_bias_sigma(double t) const {
  return spell_sigma_ < 0 ? 0.02 : spell_sigma_ + 1e-4 * std::max(0.0, t - spell_end_);
}

void OrientationFilter::update(const InertialSample& s, bool still, const glm::dvec3& hand_acceleration) {
  correction_ = {};
  // At rest the gyroscope reads its bias: a running mean over the spell (capped, so it keeps following
  // a bias that wanders with temperature).
  if (still) {
    if (still_samples_ == 0) still_m2_ = glm::dvec3(0.0);
    still_samples_ = std::min<std::size_t>(still_samples_ + 1, 500);
    const glm::dvec3 before = bias_;
    bias_ += (s.gyro - bias_) / double(still_samples_);
    still_bias_ += (s.gyro - still_bias_) / double(still_samples_);
    still_m2_ += (s.gyro - before) * (s.gyro - bias_);
    if (still_samples_ >= 10) {
      const glm::dvec3 var = still_m2_ / double(still_samples_ - 1);
      gyro_noise_ = std::sqrt((var.x + var.y + var.z) / 3);
      spell_sigma_ = gyro_noise_ / std::sqrt(double(still_samples_));
      spell_end_ = s.t;
    }
  } else {
    still_samples_ = 0;
  }
  if (!started_) {
    std::optional<glm::dquat> measured = absolute(s.accel, s.mag);
    // Start from a sample taken while the pen is about still: gravity alone (measured: a first sample
    // in a stroke's turn put the filter 95 degrees off, and the gain took seconds to bring it back).
    if (!measured || std::abs(glm::length(s.accel) - 9.81) > 0.05 * 9.81) return;
    // The hand's acceleration off, turned into the body by the orientation gravity gave: it is then
    // gravity to within that turn's error times the acceleration's share of g.
    if (glm::length(hand_acceleration) > 0)
      if (const auto better = absolute(s.accel - glm::inverse(*measured) * hand_acceleration, s.mag)) measured = better;
    q_ = *measured;
    last_t_ = s.t;
    started_ = true;
    return;
  }
  const double dt = s.t - last_t_;
  last_t_ = s.t;
  if (dt > 0 && dt < 1.0) {  // a gap of a second or more: the gyroscope's integral means nothing
    const glm::dvec3 w = s.gyro - bias_;
    const double rate = glm::length(w);
    if (rate > 0) {
      const glm::dquat turn = glm::angleAxis(rate * dt, w / rate);  // body-frame rates
      q_ = glm::normalize(q_ * turn);
    }
    const glm::dvec3 w_rest = s.gyro - still_bias_;
    if (const double rate_rest = glm::length(w_rest); rate_rest > 0)
      gyro_integral_ = glm::normalize(gyro_integral_ * glm::angleAxis(rate_rest * dt, w_rest / rate_rest));
  }
  // Gravity is what the accelerometer reads less the hand's acceleration (turned into the body by the
  // orientation as the gyroscope has it now; after a gap that orientation is stale).
  const glm::dvec3 accel = dt < 1.0 ? s.accel - glm::inverse(q_) * hand_acceleration : s.accel;
  const std::optional<glm::dquat> measured = absolute(accel, s.mag);
  recent_.add(s.t, q_ * accel, quiet_seconds);  // in the world: a turning pen's gravity stays still there
  // Too short a window to tell: the magnitude test below still applies.
  const bool is_quiet = recent_.size() < 3 || recent_.within(quiet_accel);
  if (!measured) return;
  // Trust gravity less while the pen accelerates: the gain fades as |a| leaves 9.81.
  const double off = std::abs(glm::length(accel) - 9.81) / 9.81;
  const double weight = is_quiet ? std::max(0.0, 1.0 - 5.0 * off) : 0.0;
  const double gain = dt >= 1.0 ? 1.0 : gain_ * weight;
  // The bias: the rotation still needed to reach the absolute orientation (body frame) is what the
  // gyroscope overshot; it settles at the bias over about bias_seconds (e ~ (b - b_hat) dt / gain).
  if (dt > 0 && dt < 1.0 && weight > 0) {
    const glm::dvec3 e = rotation_vector(glm::inverse(q_) * *measured);
    const double angle = glm::length(e);
    if (angle > 1e-12 && angle < 0.5) bias_ -= weight * e * (gain_ / dt) * (dt / bias_seconds_);
  }
  const glm::dquat before = q_;
  q_ = glm::normalize(glm::slerp(q_, *measured, gain));
  // The Kalman filter trusts gravity only once a whole window has been quiet: a first sample's
  // sideways push is not seen by a window of one (the rig's square started 0.3-0.8 rad off that way).
  const bool window_known = recent_.span() >= 0.9 * quiet_seconds;
  correction_ = {rotation_vector(*measured * glm::inverse(before)), window_known ? weight : 0.0,
                 rotation_vector(q_ * glm::inverse(before)), gain >= 1.0};
}

}  // namespace airclay
