// core::HugePageAllocator: large blocks are 2 MiB aligned and advised for transparent huge
// pages, small ones come from the ordinary allocator, and a vector using it behaves as a vector.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <numeric>
#include <sstream>
#include <string>

#include "core/huge_page_allocator.hpp"

namespace icesim::core {
namespace {

// The VmFlags line of the mapping that contains address p (Linux /proc/self/smaps), or "".
std::string vm_flags_of(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  const auto addr = reinterpret_cast<std::uintptr_t>(p);
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= addr && addr < hi;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return "";
}

bool transparent_huge_pages_configurable() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string s;
  std::getline(f, s);
  return !s.empty() && s.find("[never]") == std::string::npos;
}

TEST(HugePageAllocator, LargeBlocksAreAlignedAndAdvisedSmallOnesAreOrdinary) {
  HugePageAllocator<double> alloc;
  const std::size_t large = 3 * kHugePageBytes / sizeof(double) + 17;  // not a whole page count
  double* p = alloc.allocate(large);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % kHugePageBytes, 0u);
  for (std::size_t i = 0; i < large; ++i) p[i] = static_cast<double>(i);  // all of it writable
  EXPECT_EQ(p[large - 1], static_cast<double>(large - 1));
#if defined(__linux__)
  // madvise(MADV_HUGEPAGE) marks the mapping "hg" whatever memory the kernel then finds.
  if (transparent_huge_pages_configurable()) {
    const std::string flags = vm_flags_of(p);
    ASSERT_FALSE(flags.empty());
    EXPECT_NE(flags.find(" hg"), std::string::npos) << flags;
  }
#endif
  alloc.deallocate(p, large);

  const std::size_t small = kHugePageMinBytes / sizeof(double) - 1;
  double* q = alloc.allocate(small);
  ASSERT_NE(q, nullptr);
  q[0] = 1.0;
  q[small - 1] = 2.0;
  alloc.deallocate(q, small);
}

TEST(HugePageAllocator, VectorGrowsCopiesAndSwapsAcrossTheThreshold) {
  HugePageVector<std::uint64_t> v;
  const std::size_t n = kHugePageBytes / sizeof(std::uint64_t) + 1000;
  for (std::size_t i = 0; i < n; ++i) v.push_back(i * i);  // regrows from small to large blocks
  HugePageVector<std::uint64_t> w = v;
  ASSERT_EQ(w.size(), n);
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(w[i], i * i) << i;
  HugePageVector<std::uint64_t> small(10, 7);
  small.swap(w);
  EXPECT_EQ(small.size(), n);
  EXPECT_EQ(w.size(), 10u);
  EXPECT_EQ(std::accumulate(w.begin(), w.end(), std::uint64_t{0}), 70u);
  v.clear();
  v.shrink_to_fit();
  EXPECT_EQ(v.capacity(), 0u);
}

}  // namespace
}  // namespace icesim::core
