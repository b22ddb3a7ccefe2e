// The compiler's hard limits (docs/reliability.md). Each is far beyond any
// BRDF a person writes, and each has its own diagnostic, so a hostile or
// generated input stops with a reason instead of running out of time or
// memory somewhere inside.
#pragma once
#include "brdf/Diagnostic.h"
#include <cstddef>

namespace brdf {

inline constexpr size_t kMaxSourceBytes = size_t(64) << 20; // a .brdf or .bir file: 64 MiB
inline constexpr size_t kMaxLineBytes = size_t(1) << 20;    // one line: 1 MiB
inline constexpr size_t kMaxParameters = 65536;             // parameters of one BRDF
inline constexpr size_t kMaxInstructions = 1000000;         // IR instructions of one BRDF

// The size and line-length limits, for any source before it is read.
// Returns false (and reports the error) when one is exceeded.
bool checkSourceLimits(const SourceBuffer &source, DiagnosticEngine &diags);

} // namespace brdf
