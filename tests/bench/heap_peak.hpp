// The peak heap a piece of work takes (for the benchmarks' memory column): the binary's global
// operator new and delete count live bytes while a measurement runs. Memory taken with malloc
// directly (GMP's numbers) is not seen, on either side of a comparison.
#pragma once

#include <cstddef>
#include <functional>

namespace airclay::bench {

// Runs fn once and returns the most heap it held at one time above what was live before, in bytes.
std::size_t peak_heap_bytes(const std::function<void()>& fn);

}  // namespace airclay::bench
