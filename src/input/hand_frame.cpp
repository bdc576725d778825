#include "input/hand_frame.hpp"

#include <algorithm>

namespace airclay {

const Finger* Hand::finger(FingerType type) const {
  for (const Finger& f : fingers)
    if (f.type == type) return &f;
  return nullptr;
}

bool HandFrame::pressed(const std::string& key) const { return std::find(keys.begin(), keys.end(), key) != keys.end(); }

}  // namespace airclay
