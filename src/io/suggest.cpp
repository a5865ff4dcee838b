#include "io/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace hywave::io {

namespace {
char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool is_prefix(std::string_view shorter, std::string_view longer) {
  if (shorter.size() > longer.size()) return false;
  for (std::size_t i = 0; i < shorter.size(); ++i)
    if (lower(shorter[i]) != lower(longer[i])) return false;
  return true;
}
}  // namespace

int edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  // d[i][j]: distance between a[0, i) and b[0, j); rows i-2, i-1, i kept.
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  if (word.empty()) return {};
  const int allowed = word.size() <= 3 ? 1 : word.size() <= 6 ? 2 : 3;
  std::string best;
  int best_d = allowed + 1;
  for (const auto& c : candidates) {
    int d = edit_distance(word, c);
    const bool prefix = std::min(word.size(), c.size()) >= 3 &&
                        (is_prefix(word, c) || is_prefix(c, word));
    if (prefix) d = std::min(d, 1);
    if (d < best_d && d < static_cast<int>(std::max(word.size(), c.size()))) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string m = closest_match(word, candidates);
  return m.empty() ? std::string() : "; did you mean '" + m + "'?";
}

std::string suggest_and_list(std::string_view word, const std::vector<std::string>& candidates,
                             std::string_view label) {
  const std::string m = closest_match(word, candidates);
  std::string s = m.empty() ? std::string("; ") : "; did you mean '" + m + "'? ";
  return s + std::string(label) + ": " + join_names(candidates);
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) {
    if (!s.empty()) s += ", ";
    s += n;
  }
  return s;
}

}  // namespace hywave::io
