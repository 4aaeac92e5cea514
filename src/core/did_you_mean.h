// "Did you mean": the known word closest to a mistyped one, for error messages.
#pragma once

#include <string>
#include <vector>

namespace swarmsense {

// Levenshtein distance (insertions, deletions, substitutions; each costs 1).
int EditDistance(const std::string& a, const std::string& b);

// The candidate closest to `word` if it is close enough to be a typo: at most 1 edit for
// words of up to 4 letters, 2 up to 8, 3 beyond; or a candidate that starts with `word` (at
// least 3 letters), as in --pop for --population. Ties go to the earlier candidate. "" if none.
std::string ClosestWord(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'population'?)" with `prefix` before the word ("--"), or "" if nothing is close.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates,
                       const std::string& prefix = "");

}  // namespace swarmsense
