#include "heap_peak.hpp"

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<bool> counting{false};
std::atomic<long long> live{0}, peak{0};

void* allocate(std::size_t n, std::size_t alignment = 0) {
  void* p = nullptr;
  if (alignment == 0) p = std::malloc(n ? n : 1);
  else if (posix_memalign(&p, std::max(alignment, sizeof(void*)), n ? n : 1) != 0) p = nullptr;
  if (!p) throw std::bad_alloc();
  if (counting.load(std::memory_order_relaxed)) {
    const auto size = static_cast<long long>(malloc_usable_size(p));
    const long long now = live.fetch_add(size, std::memory_order_relaxed) + size;
    long long seen = peak.load(std::memory_order_relaxed);
    while (now > seen && !peak.compare_exchange_weak(seen, now, std::memory_order_relaxed)) {
    }
  }
  return p;
}

void release(void* p) {
  if (!p) return;
  if (counting.load(std::memory_order_relaxed)) live.fetch_sub(static_cast<long long>(malloc_usable_size(p)), std::memory_order_relaxed);
  std::free(p);
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
// The aligned forms too: large arrays asking for huge pages (core/huge_page_allocator.hpp) use them.
void* operator new(std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate(n, std::size_t(a)); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }

namespace airclay::bench {

std::size_t peak_heap_bytes(const std::function<void()>& fn) {
  live = 0;
  peak = 0;
  counting = true;
  fn();
  counting = false;
  return std::size_t(peak.load());
}

}  // namespace airclay::bench
