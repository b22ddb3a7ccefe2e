// Checking that text is well-formed UTF-8, for names that end up in JSON
// and in generated code, with the byte to point a diagnostic at.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace brdf {

// The offset of the first byte that does not belong to a well-formed UTF-8
// sequence (an overlong form, a surrogate, beyond U+10FFFF, or truncated),
// or std::string_view::npos when all of `text` is UTF-8.
size_t findInvalidUtf8(std::string_view text);

inline bool isValidUtf8(std::string_view text) { return findInvalidUtf8(text) == std::string_view::npos; }

// "byte 0xE9, which is not UTF-8": what a diagnostic found at `offset`.
std::string invalidUtf8Message(std::string_view text, size_t offset);

} // namespace brdf
