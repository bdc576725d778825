// The clock the pen's device threads stamp their samples with: steady, in seconds.
#pragma once

#include <chrono>

namespace airclay {

inline double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace airclay
