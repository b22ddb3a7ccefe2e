#include "brdf/LargeInputHeap.h"
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#if BRDF_LARGE_INPUT_HEAP
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

namespace brdf {

bool prepareHeapForLargeInputs() {
  constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;
  constexpr int kPad = 1 << 30;
  // Blocks up to 256 MiB from the heap rather than from mmap, nothing given
  // back while the process runs, and the heap grown a GiB at a time (address
  // space only: a page costs memory when it is first written).
  if (mallopt(M_MMAP_THRESHOLD, 256 << 20) == 0 || mallopt(M_TRIM_THRESHOLD, 0x7fffffff) == 0 ||
      mallopt(M_TOP_PAD, kPad) == 0)
    return false;
  // A block larger than what the heap has left makes it grow now, by the
  // pad; the grown range is then marked.
  void *probe = std::malloc(std::size_t(8) << 20);
  char *end = static_cast<char *>(sbrk(0));
  bool marked = false;
  if (probe && end != reinterpret_cast<char *>(-1) && static_cast<char *>(probe) < end) {
    std::uintptr_t from = (reinterpret_cast<std::uintptr_t>(probe) + kHugePage - 1) & ~(kHugePage - 1);
    std::uintptr_t to = reinterpret_cast<std::uintptr_t>(end) & ~(kHugePage - 1);
    marked = to > from && madvise(reinterpret_cast<void *>(from), to - from, MADV_HUGEPAGE) == 0;
  }
  std::free(probe);
  return marked;
}

} // namespace brdf
#else
namespace brdf {
bool prepareHeapForLargeInputs() { return false; }
} // namespace brdf
#endif
