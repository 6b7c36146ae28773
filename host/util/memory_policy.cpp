#include "util/memory_policy.h"

#include <cstdlib>  // defines __GLIBC__ on glibc, which the test below needs

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace smoothrt {

// At 970k triangles the BVH stage went from 430-480 to 270-460 ms on the
// development VM, whose page faults are slow, and peak memory fell from 610
// to 582 MB.
void keep_freed_memory() {
#if defined(__GLIBC__)
  // Some glibc releases refuse thresholds above 32 MiB; fixing the threshold
  // also stops glibc raising it by itself, so never leave it at 128 KiB.
  if (mallopt(M_MMAP_THRESHOLD, 1 << 30) == 0) mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, -1);  // -1: never trim
#endif
}

void return_freed_memory() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

}  // namespace smoothrt
