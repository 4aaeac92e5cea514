#include "src/core/did_you_mean.h"

#include <algorithm>
#include <numeric>

namespace swarmsense {

int EditDistance(const std::string& a, const std::string& b) {
  // one row of the dynamic programme at a time
  std::vector<int> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diagonal = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string ClosestWord(const std::string& word, const std::vector<std::string>& candidates) {
  // the allowed number of edits grows with the word's length
  const int allowed = word.size() <= 4 ? 1 : word.size() <= 8 ? 2 : 3;
  std::string best;
  int best_distance = allowed + 1;
  for (const std::string& candidate : candidates) {
    const int distance = EditDistance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  if (!best.empty() || word.size() < 3) return best;
  // an abbreviation: the first candidate that starts with the word
  for (const std::string& candidate : candidates)
    if (candidate.rfind(word, 0) == 0) return candidate;
  return "";
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates,
                       const std::string& prefix) {
  const std::string closest = ClosestWord(word, candidates);
  return closest.empty() ? "" : " (did you mean '" + prefix + closest + "'?)";
}

}  // namespace swarmsense
