#include "input/pen/windowed_spread.hpp"

namespace airclay {

void WindowedSpread::add(double t, const glm::dvec3& v, double seconds) {
  if (!samples_.empty() && t <= samples_.back().first) samples_.clear();
  samples_.emplace_back(t, v);
  while (samples_.size() > 1 && t - samples_.front().first > seconds) samples_.pop_front();
}

bool WindowedSpread::within(double limit) const {
  const double n = double(samples_.size());
  glm::dvec3 mean(0.0), var(0.0);
  for (const auto& [t, v] : samples_) mean += v / n;
  for (const auto& [t, v] : samples_) var += (v - mean) * (v - mean) / (n - 1);
  const double l2 = limit * limit;
  return var.x <= l2 && var.y <= l2 && var.z <= l2;
}

}  // namespace airclay
