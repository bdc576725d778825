#include "input/pen/still_detector.hpp"

#include <cmath>

namespace airclay {

bool StillDetector::update(const InertialSample& s) {
  if (!window_.empty() && (s.t <= window_.back().t || s.t - window_.back().t > options_.window_seconds)) window_.clear();
  window_.push_back(s);
  while (window_.size() > 1 && s.t - window_.front().t > options_.window_seconds) window_.pop_front();
  still_ = false;
  if (window_.size() < 4 || s.t - window_.front().t < 0.75 * options_.window_seconds) return still_;
  glm::dvec3 mean(0.0), var(0.0);
  for (const InertialSample& w : window_) mean += w.accel / double(window_.size());
  for (const InertialSample& w : window_) var += (w.accel - mean) * (w.accel - mean) / double(window_.size() - 1);
  const double limit = std::pow(options_.k * options_.accel_noise, 2);
  still_ = var.x <= limit && var.y <= limit && var.z <= limit;
  for (const InertialSample& w : window_) still_ = still_ && glm::length(w.gyro) <= options_.max_rate;
  return still_;
}

}  // namespace airclay
