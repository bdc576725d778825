#include "input/hand_frame.hpp"

namespace airclay {

const Finger* Hand::finger(FingerType type) const {
  for (const Finger& f : fingers)
    if (f.type == type) return &f;
  return nullptr;
}

}  // namespace airclay
