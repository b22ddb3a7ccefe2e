// The C library's allocator set up for one short-lived compilation of a
// possibly large input (the command-line tools call it first thing).
//
// A 10^6-node formula makes the compiler touch about 370 MB; on 4 KiB
// pages that is about 156 000 page faults, because glibc gives every large
// vector its own fresh mapping and returns freed memory to the kernel, so
// each pass faults its tables in again. The faults were a third of the
// time (docs/performance.md, "Scaling with formula size"). This keeps
// large blocks on the heap, keeps freed memory for the next pass, and asks
// for transparent huge pages over the first GiB of heap, as glibc's own
// glibc.malloc.hugetlb=1 tunable would, which a program cannot set for
// itself once it runs.
#pragma once
#include <cstdlib> // defines __GLIBC__ (through <features.h>) for the test below

// Whether the call can do anything in this build: glibc on Linux, outside
// the sanitizers' allocators (their malloc is not glibc's heap).
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define BRDF_SANITIZER_ALLOCATOR 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define BRDF_SANITIZER_ALLOCATOR 1
#endif
#if defined(__linux__) && defined(__GLIBC__) && !defined(BRDF_SANITIZER_ALLOCATOR)
#define BRDF_LARGE_INPUT_HEAP 1
#else
#define BRDF_LARGE_INPUT_HEAP 0
#endif

namespace brdf {

// Where BRDF_LARGE_INPUT_HEAP is 1; a no-op elsewhere.
// Returns whether the heap was marked for huge pages. Not for long-lived
// processes (the studio, the Python module): they would keep their peak.
bool prepareHeapForLargeInputs();

} // namespace brdf
