// A std::allocator for large arrays that asks the kernel for transparent huge pages (2 MiB). Filling
// a fresh 100 MB array otherwise costs one page fault per 4 KiB, which dominates building a BVH over
// a million faces on a virtual machine.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace airclay {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    if (bytes < kHuge) {
      if (auto* p = static_cast<T*>(std::malloc(bytes ? bytes : 1))) return p;
      throw std::bad_alloc();
    }
    void* p = nullptr;
    if (posix_memalign(&p, kHuge, bytes) != 0) throw std::bad_alloc();
    madvise(p, bytes, MADV_HUGEPAGE);  // a hint: without THP the memory is still valid
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t) { std::free(p); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

}  // namespace airclay
