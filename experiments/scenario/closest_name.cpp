#include "experiments/scenario/closest_name.hpp"

#include <algorithm>
#include <cctype>

namespace rescue::experiments {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // Optimal string alignment over three rows: a swap of neighbours is one edit.
  const std::size_t n = b.size();
  std::vector<std::size_t> before(n + 1), previous(n + 1), row(n + 1);
  for (std::size_t j = 0; j <= n; ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t change = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({previous[j] + 1, row[j - 1] + 1, previous[j - 1] + change});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        row[j] = std::min(row[j], before[j - 2] + 1);
    }
    before.swap(previous);
    previous.swap(row);
  }
  return previous[n];
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::optional<std::string> closest_name(const std::string& word,
                                        const std::vector<std::string>& candidates) {
  const std::string typed = lower(word);
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    if (c == word) return std::nullopt;
    const std::size_t d = edit_distance(typed, lower(c));
    const bool close = (d <= 2 || 3 * d <= c.size()) && d < c.size() && d < word.size();
    if (close && (!best || d < best_distance)) {
      best = c;
      best_distance = d;
    }
  }
  if (best || typed.size() < 2) return best;
  for (const auto& c : candidates)
    if (lower(c).rfind(typed, 0) == 0) {
      if (best) return std::nullopt;  // the start of several
      best = c;
    }
  return best;
}

}  // namespace rescue::experiments
