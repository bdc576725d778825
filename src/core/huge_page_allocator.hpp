// A std::allocator for large arrays that asks the kernel for transparent huge pages (2 MiB). Filling
// a fresh 100 MB array otherwise costs one page fault per 4 KiB, which dominates building a BVH over
// a million faces on a virtual machine.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <vector>

namespace airclay {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) {}

  static constexpr std::size_t kHuge = std::size_t(2) << 20;

  // Through the aligned operator new, so heap accounting (the benchmarks' peak heap) sees it.
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHuge) return static_cast<T*>(::operator new(bytes));
    void* p = ::operator new(bytes, std::align_val_t(kHuge));
    madvise(p, bytes, MADV_HUGEPAGE);  // a hint: without THP the memory is still valid
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kHuge) ::operator delete(p);
    else ::operator delete(p, std::align_val_t(kHuge));
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
};

// A vector for arrays of a mesh's size (a million elements) filled once and dropped.
template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace airclay
