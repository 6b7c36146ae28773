// Entry point of smoothrt_microbench (Google Benchmark).
#include <benchmark/benchmark.h>

#include "util/memory_policy.h"

// The CLI's allocator policy (util/memory_policy.h), so the loops measure
// what a run of the program sees rather than glibc returning every
// iteration's memory to the kernel.
int main(int argc, char** argv) {
  smoothrt::keep_freed_memory();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
