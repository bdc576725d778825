// The clock the pen's device threads stamp their samples with (steady, in seconds), and their waits.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

namespace airclay {

inline double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Sleeps `seconds` by `clock` in 5 ms steps, returning early once `stop` is set: a device thread's
// wait between tries that still stops promptly.
inline void wait_unless_stopped(const std::atomic<bool>& stop, const std::function<double()>& clock, double seconds) {
  const double until = clock() + seconds;
  while (!stop && clock() < until) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

}  // namespace airclay
