#include "core/memory_policy.hpp"

#include <malloc.h>

namespace airclay {

void keep_freed_memory_for_reuse() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's own ceiling for its moving threshold
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

}  // namespace airclay
