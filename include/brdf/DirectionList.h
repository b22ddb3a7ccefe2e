// The direction lists brdf-eval reads: one configuration per line, six
// numbers (wi, wo in the local frame) or four angles in degrees; blank
// lines and '#' comments skipped. In the library so that every reader of
// such a file (brdf-eval, the tests' generators) accepts the same text and
// reports the same errors.
#pragma once
#include "brdf/Expected.h"
#include "brdf/StressSet.h" // DirectionPair
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

struct DirectionListOptions {
  bool angles = false;    // theta_i phi_i theta_o phi_o per line, in degrees
  bool normalize = false; // else a vector whose length is not 1 within 1e-6 is an error
  // wo alone per line (brdf-eval --sample): three numbers, or theta_o phi_o
  // with `angles`; the pair's wi is left zero.
  bool outgoingOnly = false;
};

// Parses `text`, or fails with "NAME:LINE: why" naming the first bad line.
Status parseDirectionList(std::string_view text, std::string_view name, const DirectionListOptions &options,
                          std::vector<DirectionPair> &out);

} // namespace brdf
