// A hint for the large arrays the BVH code fills once, front to back.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace smoothrt::bvh_detail {

// Asks Linux to back the whole 2 MiB pages inside [p, p + bytes) with huge
// pages. A million primitives make about 150 MB of fresh arrays, and faulting
// them in 4 KiB at a time was a third of the build time and four fifths of the
// flattening time on a virtual machine (the usual system setting is
// "madvise", so nothing happens unasked). Only advice: where it is refused or
// unsupported, nothing changes. Call it before the memory is first written.
inline void advise_huge_pages([[maybe_unused]] const void* p,
                              [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto start = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t first = (start + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t last = (start + bytes) & ~(kHuge - 1);
  if (last > first) {
    madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
#endif
}

}  // namespace smoothrt::bvh_detail
