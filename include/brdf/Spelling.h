// "Did you mean ...?" suggestions by edit distance.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

// Edit distance (Levenshtein with adjacent transpositions), case-sensitive.
unsigned editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word` within a distance that scales with its
// length (1 for short names, up to a third of the length); "" when none is
// or when `word` is shorter than three letters.
std::string closestMatch(std::string_view word, const std::vector<std::string> &candidates);

} // namespace brdf
