"""Statistics of the report: summaries and Mann-Whitney U tests (scipy.stats)."""

import math

from scipy import stats


def mean_sd(values):
    """Mean and sample standard deviation (n - 1); sd is 0 for a single value."""
    values = list(values)
    if not values:
        return math.nan, math.nan
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, 0.0
    squares = sum((v - mean) ** 2 for v in values)
    return mean, math.sqrt(squares / (len(values) - 1))


def mann_whitney(first, second):
    """Two-sided Mann-Whitney U test of `first` against `second`.

    Returns a dict with
      u:    U of `first` (pairs where first > second, ties count one half),
      p:    two-sided p value (scipy's exact distribution for small samples without ties,
            else the normal approximation with tie and continuity corrections),
      a12:  Vargha-Delaney A12 = u / (n1 n2), the probability that a value of `first` beats
            one of `second` (0.5: no effect),
      r:    rank-biserial correlation 2 A12 - 1, in [-1, 1],
      n1, n2: sample sizes.
    """
    first, second = list(first), list(second)
    n1, n2 = len(first), len(second)
    if n1 == 0 or n2 == 0:
        raise ValueError("Mann-Whitney U needs two non-empty samples")
    result = stats.mannwhitneyu(first, second, alternative="two-sided")
    u = float(result.statistic)
    p = float(result.pvalue)
    a12 = u / (n1 * n2)
    return {"u": u, "p": p, "a12": a12, "r": 2 * a12 - 1, "n1": n1, "n2": n2}
