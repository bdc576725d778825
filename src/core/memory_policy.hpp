// How the application keeps freed memory. An edit rebuilds meshes of the same size again and again
// (a sketch surface after every curve, a Boolean preview after every move); by default glibc gives
// large blocks back to the kernel when they are freed, and the next rebuild faults every page in
// again: on a virtual machine that was half of a sketch surface update (31 -> 15-19 ms).
#pragma once

#include <cstdint>

namespace airclay {

// Keeps freed blocks up to 32 MiB in the process (heap, not mmap) and trims the heap only above
// freed_memory_kept_bytes() free. The application calls it first thing; the benchmarks too, so they
// measure what it runs.
void keep_freed_memory_for_reuse();

// How much freed memory the heap keeps before it gives any back: an eighth of the RAM, between 512 MiB
// and 2 GiB. A million-face Boolean's four results and their working arrays are 1.1 GiB: with 512 MiB
// the heap was given back after each one and the next faulted it all in again.
std::int64_t freed_memory_kept_bytes();

}  // namespace airclay
