#include "brdf/Spelling.h"
#include <algorithm>

namespace brdf {

// Optimal string alignment distance: Levenshtein plus the transposition
// of two adjacent letters as one edit ("alpah" is one edit from "alpha").
// Only the band of cells within `maxDistance` of the diagonal can hold a
// distance that small, so only the band is computed, three rows at a time
// (as clang's typo correction does): O(length x maxDistance) time, O(length)
// memory, and it stops as soon as two whole rows exceed the cut-off.
unsigned editDistance(std::string_view a, std::string_view b, unsigned maxDistance) {
  size_t n = a.size(), m = b.size();
  const unsigned tooFar = maxDistance + 1;
  if ((n > m ? n - m : m - n) > maxDistance)
    return tooFar;
  auto capped = [&](size_t x) { return unsigned(std::min<size_t>(x, tooFar)); };
  std::vector<unsigned> older(m + 1, tooFar), previous(m + 1, tooFar), current(m + 1, tooFar);
  for (size_t j = 0; j <= m; ++j)
    previous[j] = capped(j);
  unsigned olderMinimum = tooFar;
  for (size_t i = 1; i <= n; ++i) {
    size_t lo = i > maxDistance ? i - maxDistance : 1, hi = std::min(m, i + maxDistance);
    // The cells just outside the band, which the next row reads.
    current[lo - 1] = lo == 1 ? capped(i) : tooFar;
    if (hi + 1 <= m)
      current[hi + 1] = tooFar;
    unsigned minimum = current[lo - 1];
    for (size_t j = lo; j <= hi; ++j) {
      unsigned cost = a[i - 1] == b[j - 1] ? 0 : 1;
      unsigned d = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d = std::min(d, older[j - 2] + 1);
      current[j] = std::min(d, tooFar);
      minimum = std::min(minimum, current[j]);
    }
    if (minimum == tooFar && olderMinimum == tooFar)
      return tooFar;
    olderMinimum = minimum;
    std::swap(older, previous);
    std::swap(previous, current);
  }
  return previous[m];
}

std::string closestMatch(std::string_view word, const std::vector<std::string> &candidates) {
  // One- and two-letter names are too close to everything to guess at.
  if (word.size() < 3)
    return "";
  unsigned limit = std::min<unsigned>(kMaxSuggestionDistance, std::max<unsigned>(1, unsigned(word.size() / 3)));
  std::string best;
  unsigned bestDistance = limit + 1;
  for (const std::string &c : candidates) {
    if (c == word || c.size() < 2)
      continue;
    // Only a strictly closer candidate can win: cut the search off there.
    unsigned d = editDistance(word, c, bestDistance - 1);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
      if (d == 1)
        break; // nothing but the word itself is closer
    }
  }
  return best;
}

} // namespace brdf
