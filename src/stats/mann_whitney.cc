#include "src/stats/mann_whitney.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace swarmsense {

MannWhitney MannWhitneyU(std::span<const double> a, std::span<const double> b) {
  const size_t na = a.size(), nb = b.size(), n = na + nb;
  // pool and sort (ties broken by index: a stable order), then mid-ranks for ties
  std::vector<double> pooled(a.begin(), a.end());
  pooled.insert(pooled.end(), b.begin(), b.end());
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t i, size_t j) { return pooled[i] < pooled[j]; });
  std::vector<double> rank(n);
  double tie_term = 0;
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j + 1 < n && pooled[order[j + 1]] == pooled[order[i]]) ++j;
    const double mid = 0.5 * (i + j) + 1;  // ranks start at 1
    for (size_t k = i; k <= j; ++k) rank[order[k]] = mid;
    const double t = static_cast<double>(j - i + 1);
    tie_term += t * t * t - t;
    i = j + 1;
  }
  // U of the first sample and its normal approximation
  double ra = 0;
  for (size_t i = 0; i < na; ++i) ra += rank[i];
  MannWhitney result;
  result.u = ra - na * (na + 1) / 2.0;
  result.effect = result.u / (static_cast<double>(na) * nb);
  const double mu = na * nb / 2.0;
  const double variance =
      na * nb / 12.0 * ((n + 1) - (n > 1 ? tie_term / (static_cast<double>(n) * (n - 1)) : 0.0));
  if (variance <= 0) return result;  // every value equal: no evidence either way, p = 1
  const double z = std::max(0.0, std::fabs(result.u - mu) - 0.5) / std::sqrt(variance);
  result.p = std::erfc(z / std::sqrt(2.0));
  return result;
}

}  // namespace swarmsense
