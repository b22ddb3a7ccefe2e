#include "brdf/Spelling.h"
#include <algorithm>

namespace brdf {

// Optimal string alignment distance: Levenshtein plus the transposition
// of two adjacent letters as one edit ("alpah" is one edit from "alpha").
unsigned editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<unsigned>> d(a.size() + 1, std::vector<unsigned>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i)
    d[i][0] = unsigned(i);
  for (size_t j = 0; j <= b.size(); ++j)
    d[0][j] = unsigned(j);
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      unsigned cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

std::string closestMatch(std::string_view word, const std::vector<std::string> &candidates) {
  // One- and two-letter names are too close to everything to guess at.
  if (word.size() < 3)
    return "";
  unsigned limit = std::max<unsigned>(1, unsigned(word.size()) / 3);
  std::string best;
  unsigned bestDistance = limit + 1;
  for (const std::string &c : candidates) {
    if (c == word || c.size() < 2)
      continue;
    unsigned d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

} // namespace brdf
