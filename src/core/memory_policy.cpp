#include "core/memory_policy.hpp"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>

namespace airclay {

std::int64_t freed_memory_kept_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  const std::int64_t ram = pages > 0 && page > 0 ? std::int64_t(pages) * page : std::int64_t(4) << 30;
  // mallopt takes an int: at most 2 GiB - 1; never under the 512 MiB kept before.
  return std::clamp<std::int64_t>(ram / 8, std::int64_t(512) << 20, (std::int64_t(1) << 31) - 1);
}

void keep_freed_memory_for_reuse() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's own ceiling for its moving threshold
  mallopt(M_TRIM_THRESHOLD, int(freed_memory_kept_bytes()));
}

}  // namespace airclay
