// prepareHeapForLargeInputs: after it, a large block comes from a heap
// range that the kernel holds eligible for transparent huge pages
// (/proc/self/smaps says so), where the system has them; under the
// sanitizers' allocators and off glibc/Linux it does nothing.
#include "brdf/LargeInputHeap.h"
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define SANITIZED_ALLOCATOR 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SANITIZED_ALLOCATOR 1
#endif

// The smaps entry of the mapping that holds p: its "THPeligible" value.
static int hugePageEligibility(const void *p) {
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  auto at = reinterpret_cast<std::uintptr_t>(p);
  while (std::getline(smaps, line)) {
    std::uintptr_t from = 0, to = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> from >> dash >> to && dash == '-') {
      inside = from <= at && at < to;
      continue;
    }
    if (inside && line.rfind("THPeligible:", 0) == 0)
      return std::stoi(line.substr(12));
  }
  return -1;
}

TEST_CASE("the tools' heap takes large blocks from huge-page memory", "[heap]") {
  bool marked = brdf::prepareHeapForLargeInputs();
#if defined(__linux__) && defined(__GLIBC__) && !defined(SANITIZED_ALLOCATOR)
  std::ifstream setting("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  std::getline(setting, modes);
  if (modes.empty() || modes.find("[never]") != std::string::npos) {
    WARN("transparent huge pages are off on this system: " << modes);
    return;
  }
  REQUIRE(marked);
  // Larger than glibc's default mmap threshold (128 KiB, 32 MiB at most
  // when it adapts): before the call such a block was a mapping of its own.
  void *block = std::malloc(std::size_t(64) << 20);
  REQUIRE(block);
  // Its middle: the marked range starts at the first 2 MiB boundary past
  // where the heap's top was, so a block's first bytes may lie before it.
  CHECK(hugePageEligibility(static_cast<char *>(block) + (std::size_t(32) << 20)) == 1);
  std::free(block);
#else
  CHECK_FALSE(marked);
#endif
}
