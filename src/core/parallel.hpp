// A loop split over the machine's cores in contiguous ranges. For work over a mesh's elements where
// each range writes only its own elements; small loops run on the calling thread.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace airclay {

// Calls body(begin, end) on ranges covering [0, n), at most one per core, the first on this thread.
// body must not throw (an exception on another thread would end the program).
template <class Body>
void parallel_ranges(std::size_t n, Body&& body, std::size_t min_per_thread = 16384) {
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t parts = std::clamp<std::size_t>(n / std::max<std::size_t>(1, min_per_thread), 1, cores);
  if (parts == 1) {
    body(std::size_t(0), n);
    return;
  }
  std::vector<std::jthread> others;
  others.reserve(parts - 1);
  for (std::size_t k = 1; k < parts; ++k)
    others.emplace_back([&body, k, n, parts] { body(n * k / parts, n * (k + 1) / parts); });
  body(std::size_t(0), n / parts);
}

}  // namespace airclay
