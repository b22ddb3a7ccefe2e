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

namespace brdf {

// On glibc/Linux outside the sanitizers' allocators; a no-op elsewhere.
// Returns whether the heap was marked for huge pages. Not for long-lived
// processes (the studio, the Python module): they would keep their peak.
bool prepareHeapForLargeInputs();

} // namespace brdf
