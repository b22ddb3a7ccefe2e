// prepareHeapForLargeInputs, called first in a fresh process as the tools
// do: after it, a large block comes from a heap range that the kernel holds
// eligible for transparent huge pages (/proc/self/smaps says so), where the
// system has them; under the sanitizers' allocators and off glibc/Linux it
// does nothing.
#include "brdf/LargeInputHeap.h"
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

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

// The tools call it first thing in a fresh process. This process's heap
// may already hold other test cases' blocks (when the whole binary runs in
// one process), so the check runs in a new one: this binary, with the
// hidden test case below alone.
TEST_CASE("the tools' heap takes large blocks from huge-page memory", "[heap]") {
#if defined(__linux__)
  char self[4096];
  ssize_t length = readlink("/proc/self/exe", self, sizeof self - 1);
  REQUIRE(length > 0);
  self[length] = 0;
  std::string command = std::string("'") + self + "' '[.heap-in-a-fresh-process]' > /dev/null 2>&1";
  CHECK(std::system(command.c_str()) == 0);
#else
  CHECK_FALSE(brdf::prepareHeapForLargeInputs());
#endif
}

TEST_CASE("the heap in a fresh process", "[.heap-in-a-fresh-process]") {
  bool marked = brdf::prepareHeapForLargeInputs();
#if BRDF_LARGE_INPUT_HEAP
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
