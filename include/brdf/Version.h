// The compiler's version, printed by every tool's --version and in
// generated files.
#pragma once

namespace brdf {
inline constexpr const char *kVersion = "0.1.0";
} // namespace brdf
