// Mann-Whitney U test (Wilcoxon rank-sum) of two independent samples.
//
// U_a = R_a - n_a (n_a + 1) / 2, R_a the sum of a's ranks in the pooled sample (ties get the
// mean of their ranks). The two-sided p-value uses the normal approximation with the tie
// correction and a continuity correction of 1/2:
//   mu = n_a n_b / 2,  sigma^2 = n_a n_b / 12 * ((n + 1) - sum_t (t^3 - t) / (n (n - 1))),
//   z = (|U_a - mu| - 1/2) / sigma,  p = erfc(z / sqrt 2)
// (what scipy.stats.mannwhitneyu(method="asymptotic") reports). The effect size is the
// common-language one, U_a / (n_a n_b): the probability that a random a exceeds a random b.
#pragma once

#include <span>

namespace swarmsense {

struct MannWhitney {
  double u = 0;         // U of the first sample
  double p = 1;         // two-sided p-value
  double effect = 0.5;  // U / (n_a n_b)
};

// Compares `a` with `b` (each non-empty).
MannWhitney MannWhitneyU(std::span<const double> a, std::span<const double> b);

}  // namespace swarmsense
