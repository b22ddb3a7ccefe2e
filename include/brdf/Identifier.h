// Identifiers as papers write them and as generated code spells them: the
// language allows Greek letters in names (α, θ_d); every target spells
// them in ASCII (alpha, theta_d), and reflection gives both.
#pragma once
#include <string>
#include <string_view>

namespace brdf {

// The ASCII name of a Greek letter encoded in UTF-8 at the start of
// `text` ("alpha" for α, "Omega" for Ω), with its length in bytes; an
// empty name when `text` does not start with one.
struct GreekLetter {
  std::string_view ascii;
  size_t bytes = 0;
};
GreekLetter greekLetterAt(std::string_view text);

// `name` with every Greek letter spelled in ASCII and every other byte
// that cannot be in a C identifier replaced by '_'.
std::string asciiIdentifier(std::string_view name);

} // namespace brdf
