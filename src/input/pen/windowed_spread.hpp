// The spread of a 3-vector signal over the last few tenths of a second: the still detector's and the
// orientation filter's test of a quiet accelerometer.
#pragma once

#include <deque>
#include <utility>

#include "core/math.hpp"

namespace airclay {

class WindowedSpread {
 public:
  // Adds v at time t and drops what is older than `seconds` before it (time going back starts afresh).
  void add(double t, const glm::dvec3& v, double seconds);
  std::size_t size() const { return samples_.size(); }
  double span() const { return samples_.empty() ? 0.0 : samples_.back().first - samples_.front().first; }
  double first_time() const { return samples_.front().first; }  // the window's oldest sample (not empty)
  // Whether each axis's sample variance is at most limit^2 (needs two samples or more).
  bool within(double limit) const;

 private:
  std::deque<std::pair<double, glm::dvec3>> samples_;
};

}  // namespace airclay
