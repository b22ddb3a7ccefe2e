// "Did you mean ...?" suggestions by edit distance.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

// The most edits a suggestion may be from what was written, whatever its
// length: beyond that it is a different name, not a typo, and the cut-off
// keeps the search linear in the name's length.
constexpr unsigned kMaxSuggestionDistance = 5;

// Edit distance (Levenshtein with adjacent transpositions), case-sensitive;
// any distance above `maxDistance` is reported as maxDistance + 1.
unsigned editDistance(std::string_view a, std::string_view b, unsigned maxDistance = 1u << 30);

// The candidate closest to `word` within a distance that scales with its
// length (1 for short names, a third of the length, at most
// kMaxSuggestionDistance); "" when none is or when `word` is shorter than
// three letters. Time O(candidates x length x distance).
std::string closestMatch(std::string_view word, const std::vector<std::string> &candidates);

} // namespace brdf
