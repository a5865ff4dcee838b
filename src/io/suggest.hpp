#pragma once
// "Did you mean ...?" for misspelt keys and choices.
#include <string>
#include <string_view>
#include <vector>

namespace hywave::io {

// Optimal-string-alignment (Damerau-Levenshtein) distance, case-insensitive.
int edit_distance(std::string_view a, std::string_view b);

// The candidate closest to `word`, or "" when none is close enough to be a likely
// misspelling (distance 1 for words up to 3 letters, 2 up to 6, else 3; a word that
// is a prefix of a candidate, or the reverse, counts as close: wendland -> wendland_c2).
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

// "; did you mean 'x'?" or "" when nothing is close.
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

// "; did you mean 'x'? <label>: a, b, c" or "; <label>: a, b, c" when nothing is close.
std::string suggest_and_list(std::string_view word, const std::vector<std::string>& candidates,
                             std::string_view label);

// "a, b, c"
std::string join_names(const std::vector<std::string>& names);

}  // namespace hywave::io
