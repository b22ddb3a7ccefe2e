// A note from a pass about what it did to the program and why, tied to the
// source line it concerns: `brdf-opt --remarks` prints them, as clang's
// -Rpass does.
#pragma once
#include "brdf/SourceBuffer.h"
#include <string>
#include <vector>

namespace brdf {

struct Remark {
  std::string pass;
  SourceLocation loc;
  std::string message;
};

// "FILE:LINE:COL: remark: PASS: MESSAGE" (no position when it has none).
std::string formatRemark(const std::string &file, const Remark &remark);

} // namespace brdf
