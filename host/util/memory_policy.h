// How the process asks glibc to treat freed memory. The pipeline frees
// hundreds of megabytes between stages (smoothing's temporaries, the BVH
// builder's scratch) and then asks for as much again; glibc would hand big
// blocks back to the kernel and fault fresh pages in for the next stage.
#pragma once

namespace smoothrt {

// Keeps freed blocks in the heap for reuse (blocks under 1 GiB come from the
// main thread's heap, and the heap is never trimmed; worker threads' arenas
// still map blocks over 64 MiB of their own). Call once at start-up, before any
// large allocation; a no-op outside glibc (and under the sanitizers, whose
// allocator ignores it).
void keep_freed_memory();

// Hands the freed blocks that keep_freed_memory() holds back to the kernel
// (malloc_trim), so that one job's peak does not become the next one's
// starting point (bench, between inputs). A no-op outside glibc.
void return_freed_memory();

}  // namespace smoothrt
