#include "pbs/core/error.h"

#include <algorithm>
#include <cctype>

namespace pbs {
namespace {

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string NearMiss(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::size_t d = EditDistance(word, c);
    if (best.empty() || d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  // A typo changes a few characters: allow about half of the shorter word, at least two.
  const std::size_t limit = std::max<std::size_t>(2, (std::min(word.size(), best.size()) + 1) / 2);
  if (!best.empty() && best_distance <= limit) return best;
  // Same stem, other suffix ("cell_size" for "cell_m"): the stem before the first '_' decides.
  const auto stem = [](std::string_view s) { return s.substr(0, s.find('_')); };
  if (stem(word).size() >= 3 && stem(word).size() < word.size())
    for (const auto& c : candidates)
      if (stem(c) == stem(word) && stem(c).size() < c.size()) return c;
  return std::string();
}

std::string DidYouMean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string near = NearMiss(word, candidates);
  std::string out;
  if (near.empty()) return out;
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on the chained operator+ here.
  out.append(" (did you mean '").append(near).append("'?)");
  return out;
}

}  // namespace pbs
