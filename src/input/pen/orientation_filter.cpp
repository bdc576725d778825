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

void OrientationFilter::update(const InertialSample& s, bool still, const std::optional<HandAcceleration>& hand) {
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
    // The hand's acceleration off (its latest, turned into the body by the orientation gravity gave):
    // gravity to within that turn's error times the acceleration's share of g.
    if (hand)
      if (const auto better = absolute(s.accel - glm::inverse(*measured) * hand->world, s.mag)) measured = better;
    q_ = *measured;
    last_t_ = s.t;
    started_ = true;
    past_.clear();
    past_.push_back({s.t, q_, s.accel, s.mag});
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
  if (!past_.empty() && s.t <= past_.back().t) past_.clear();  // time went back
  past_.push_back({s.t, q_, s.accel, s.mag});
  while (past_.front().t < s.t - history_seconds) past_.pop_front();
  // The sample gravity is taken from: this one, or where the hand's acceleration is known for an
  // earlier one (the cameras' fit is best in the middle of its window), that one less it - its
  // orientation is the estimate of then, kept up with every correction since. Not after a gap: the
  // orientation is set afresh from this sample.
  const Past* from = &past_.back();
  glm::dvec3 accel = s.accel;
  if (hand && dt < 1.0) {
    const double tolerance = 0.6 * std::max(dt, 1e-3);
    const auto nearest = std::min_element(past_.begin(), past_.end(), [&](const Past& a, const Past& b) {
      return std::abs(a.t - hand->t) < std::abs(b.t - hand->t);
    });
    if (std::abs(nearest->t - hand->t) <= tolerance) from = &*nearest, accel = from->accel - glm::inverse(from->q) * hand->world;
  }
  const std::optional<glm::dquat> measured = absolute(accel, from->mag);
  // The quiet test on this sample, less the hand's acceleration as last known (the window is in time
  // order; a tenth of a second's lag is small beside quiet_accel).
  recent_.add(s.t, q_ * s.accel - (hand ? hand->world : glm::dvec3(0.0)), quiet_seconds);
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
    const glm::dvec3 e = rotation_vector(glm::inverse(from->q) * *measured);
    const double angle = glm::length(e);
    if (angle > 1e-12 && angle < 0.5) bias_ -= weight * e * (gain_ / dt) * (dt / bias_seconds_);
  }
  // The error in the world (from the sample's orientation to gravity and north's), taken off now: a
  // share `gain` of the way, and the same turn given to the kept orientations.
  const glm::dquat error = *measured * glm::inverse(from->q);
  const glm::dquat before = q_;
  q_ = glm::normalize(glm::slerp(q_, glm::normalize(error * q_), gain));
  const glm::dquat applied = q_ * glm::inverse(before);
  for (Past& p : past_) p.q = glm::normalize(applied * p.q);
  // The Kalman filter trusts gravity only once a whole window has been quiet: a first sample's
  // sideways push is not seen by a window of one (the rig's square started 0.3-0.8 rad off that way).
  const bool window_known = recent_.span() >= 0.9 * quiet_seconds;
  correction_ = {rotation_vector(error), window_known ? weight : 0.0, rotation_vector(applied), gain >= 1.0};
}

}  // namespace airclay
