// A hint for the large arrays filled once, front to back: BVH arrays, the
// triangle boxes, a trace's pixels.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace smoothrt {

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

// Room for n elements in `v`, on huge pages where that needs fresh memory.
template <class T>
void reserve_on_huge_pages(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) {
    v.reserve(n);
    advise_huge_pages(v.data(), n * sizeof(T));
  }
}

// `v` resized to n value-initialised elements, on huge pages where it needs
// fresh memory for them.
template <class T>
void resize_on_huge_pages(std::vector<T>& v, std::size_t n) {
  reserve_on_huge_pages(v, n);
  v.resize(n);
}

// Room for `more` elements after v.size(), growing geometrically (so that
// appending object after object stays linear) and on huge pages: for arrays
// filled in runs whose lengths are known only run by run.
template <class T>
void reserve_more_on_huge_pages(std::vector<T>& v, std::size_t more) {
  const std::size_t need = v.size() + more;
  if (v.capacity() < need)
    reserve_on_huge_pages(v, std::max(need, v.capacity() + v.capacity() / 2));
}

}  // namespace smoothrt
