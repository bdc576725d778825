#include "input/hand_source.hpp"

#include <cmath>

namespace airclay {

std::optional<HandFrame> RecordingSource::poll(double now) {
  if (recording_.frames.empty()) return std::nullopt;
  const double start = recording_.frames.front().t;
  const double length = std::max(recording_.duration(), 1e-3);
  double t = start + now;
  double loops = 0;
  if (now > length) {
    if (!loop_) return std::nullopt;
    loops = std::floor(now / length);
    t = start + (now - loops * length);
  }
  HandFrame frame = *recording_.at(t);
  frame.t += loops * length;  // keep time increasing for the recognisers
  return frame;
}

}  // namespace airclay
