#include "brdf/Utf8.h"
#include <cstdio>

namespace brdf {

size_t findInvalidUtf8(std::string_view text) {
  size_t i = 0;
  while (i < text.size()) {
    unsigned char c = (unsigned char)text[i];
    if (c < 0x80) {
      ++i;
      continue;
    }
    // The ranges of RFC 3629 section 4: the second byte's range depends on
    // the first, which rules out overlong forms, surrogates and > U+10FFFF.
    size_t length;
    unsigned char low = 0x80, high = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0)
        low = 0xA0;
      if (c == 0xED)
        high = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0)
        low = 0x90;
      if (c == 0xF4)
        high = 0x8F;
    } else {
      return i;
    }
    for (size_t k = 1; k < length; ++k) {
      if (i + k >= text.size())
        return i;
      unsigned char d = (unsigned char)text[i + k];
      if (d < (k == 1 ? low : 0x80) || d > (k == 1 ? high : 0xBF))
        return i;
    }
    i += length;
  }
  return std::string_view::npos;
}

std::string invalidUtf8Message(std::string_view text, size_t offset) {
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02X", unsigned((unsigned char)text[offset]));
  return std::string("byte ") + byte + ", which is not UTF-8";
}

} // namespace brdf
