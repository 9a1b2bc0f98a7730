#pragma once
// An allocator that backs large arrays with 2 MiB pages (Linux transparent huge pages). Why: at
// N = 100 000 floes the per-floe arrays that a contact pair reads by floe id (states, posed
// shape data, masses, forces) span hundreds of MB. In 4 KiB pages that is far more than the
// TLB covers, so each pair's partner costs page walks (expensive under virtualisation, where
// they are two-level) that no prefetch hides; in 2 MiB pages the same data needs a few hundred
// TLB entries. The kernel decides: with THP set to "madvise" (Debian's default) the madvise call
// enables it for these blocks, with "never" it is a no-op and the arrays are ordinary memory.
// Blocks of kHugePageMinBytes (64 KiB) or more are rounded up to whole huge pages: for the
// pipeline's few mid-sized arrays (the pose cache, the pair lists of a 1000-floe field) that
// costs at most 2 MiB each. Smaller blocks come from the ordinary allocator.
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace icesim::core {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
inline constexpr std::size_t kHugePageMinBytes = std::size_t{64} << 10;  // see above

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() noexcept = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT: rebinding is implicit

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePageMinBytes) return std::allocator<T>{}.allocate(n);
    const std::size_t rounded = (bytes + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    void* p = std::aligned_alloc(kHugePageBytes, rounded);
    if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePageMinBytes) {
      std::allocator<T>{}.deallocate(p, n);
    } else {
      std::free(p);
    }
  }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

// A vector whose large buffers live in huge pages.
template <class T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace icesim::core
