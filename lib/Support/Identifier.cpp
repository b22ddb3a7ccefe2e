#include <cstdint>
#include <cstdio>
#include "brdf/Identifier.h"
#include <cctype>

namespace brdf {

namespace {
struct Letter {
  char32_t code;
  const char *ascii;
};
// The Greek alphabet (U+0391..U+03C9) and the variant forms papers use.
constexpr Letter kGreek[] = {
    {0x391, "Alpha"}, {0x392, "Beta"},  {0x393, "Gamma"}, {0x394, "Delta"},  {0x395, "Epsilon"}, {0x396, "Zeta"},
    {0x397, "Eta"},   {0x398, "Theta"}, {0x399, "Iota"},  {0x39A, "Kappa"},  {0x39B, "Lambda"},  {0x39C, "Mu"},
    {0x39D, "Nu"},    {0x39E, "Xi"},    {0x39F, "Omicron"}, {0x3A0, "Pi"},   {0x3A1, "Rho"},     {0x3A3, "Sigma"},
    {0x3A4, "Tau"},   {0x3A5, "Upsilon"}, {0x3A6, "Phi"}, {0x3A7, "Chi"},    {0x3A8, "Psi"},     {0x3A9, "Omega"},
    {0x3B1, "alpha"}, {0x3B2, "beta"},  {0x3B3, "gamma"}, {0x3B4, "delta"},  {0x3B5, "epsilon"}, {0x3B6, "zeta"},
    {0x3B7, "eta"},   {0x3B8, "theta"}, {0x3B9, "iota"},  {0x3BA, "kappa"},  {0x3BB, "lambda"},  {0x3BC, "mu"},
    {0x3BD, "nu"},    {0x3BE, "xi"},    {0x3BF, "omicron"}, {0x3C0, "pi"},   {0x3C1, "rho"},     {0x3C2, "sigma"},
    {0x3C3, "sigma"}, {0x3C4, "tau"},   {0x3C5, "upsilon"}, {0x3C6, "phi"},  {0x3C7, "chi"},     {0x3C8, "psi"},
    {0x3C9, "omega"}, {0x3D1, "theta"}, {0x3D5, "phi"},   {0x3F5, "epsilon"}, {0x3D6, "pi"},
};
} // namespace

GreekLetter greekLetterAt(std::string_view text) {
  // Every Greek letter above is two bytes in UTF-8: 110xxxxx 10xxxxxx.
  if (text.size() < 2 || ((unsigned char)text[0] & 0xE0) != 0xC0 || ((unsigned char)text[1] & 0xC0) != 0x80)
    return {};
  char32_t code = char32_t(((unsigned char)text[0] & 0x1F) << 6 | ((unsigned char)text[1] & 0x3F));
  for (const Letter &l : kGreek)
    if (l.code == code)
      return {l.ascii, 2};
  return {};
}

std::string asciiIdentifier(std::string_view name) {
  std::string out;
  for (size_t i = 0; i < name.size();) {
    if (GreekLetter g = greekLetterAt(name.substr(i)); g.bytes) {
      out += g.ascii;
      i += g.bytes;
      continue;
    }
    unsigned char c = (unsigned char)name[i];
    if (c < 0x80) {
      out += std::isalnum(c) || c == '_' ? char(c) : '_';
      ++i;
      continue;
    }
    // Any other character as its code point, "u00e9" for é, so that two
    // names stay two (é and ü were both "__", which WGSL and GLSL reject);
    // a byte that does not start a UTF-8 character as "x" and its value.
    size_t length = (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    char text[16];
    if (length && i + length <= name.size()) {
      uint32_t code = c & (0x7F >> length);
      bool ok = true;
      for (size_t k = 1; k < length; ++k) {
        unsigned char t = (unsigned char)name[i + k];
        ok &= (t & 0xC0) == 0x80;
        code = (code << 6) | (t & 0x3F);
      }
      if (ok) {
        std::snprintf(text, sizeof text, "u%04x", unsigned(code));
        out += text;
        i += length;
        continue;
      }
    }
    std::snprintf(text, sizeof text, "x%02x", unsigned(c));
    out += text;
    ++i;
  }
  return out;
}

} // namespace brdf
