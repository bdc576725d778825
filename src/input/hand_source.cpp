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
  frame.keys.clear();
  for (;;) {  // the keys of every frame up to now, each once
    const HandFrame& f = recording_.frames[next_];
    if (f.t - start + lap_ * length > now) break;
    frame.keys.insert(frame.keys.end(), f.keys.begin(), f.keys.end());
    if (++next_ == recording_.frames.size()) {
      next_ = 0;
      lap_ += 1;
    }
  }
  return frame;
}

std::optional<std::vector<HandFrame>> RecordingSource::poll_all(double now) {
  if (recording_.frames.empty()) return std::nullopt;
  const double start = recording_.frames.front().t;
  const double length = std::max(recording_.duration(), 1e-3);
  std::vector<HandFrame> out;
  while (loop_ || lap_ == 0) {
    const HandFrame& f = recording_.frames[next_];
    if (f.t - start + lap_ * length > now) break;
    out.push_back(f);
    out.back().t += lap_ * length;  // time keeps increasing for the recognisers
    if (++next_ == recording_.frames.size()) {
      next_ = 0;
      lap_ += 1;
    }
  }
  if (out.empty() && !loop_ && lap_ > 0) return std::nullopt;  // played to its end
  return out;
}

}  // namespace airclay
