"""Run-level statistics of the replication (issue 28; design in docs/campaigns.md, "The
replication at the thesis' level"): paired and unpaired tests, Holm's correction within a
family of claims, and effect sizes with bootstrap intervals. Pure functions of lists of
numbers; scipy for the tests, numpy for the bootstrap. Mann-Whitney U, A12 and mean +- sd are
report_stats'."""

import math

import numpy as np
from scipy import stats

BOOTSTRAP_RESAMPLES = 10000
BOOTSTRAP_SEED = 28


def holm(p_values):
    """Holm's step-down adjusted p values, in the input's order."""
    m = len(p_values)
    order = sorted(range(m), key=lambda i: p_values[i])
    adjusted = [0.0] * m
    running = 0.0
    for rank, i in enumerate(order):
        running = max(running, min(1.0, (m - rank) * p_values[i]))
        adjusted[i] = running
    return adjusted


def wilcoxon_p(first, second):
    """Two-sided Wilcoxon signed-rank p over the pairs (first[k], second[k]); zero differences
    dropped (scipy's 'wilcox'); exact for small n without ties. NaN when every pair ties."""
    differences = [x - y for x, y in zip(first, second)]
    if all(d == 0 for d in differences):
        return math.nan
    return float(stats.wilcoxon(first, second, alternative="two-sided").pvalue)


def _rng():
    return np.random.default_rng(BOOTSTRAP_SEED)


def a12_interval(first, second, resamples=BOOTSTRAP_RESAMPLES):
    """95 % bootstrap percentile interval of A12, resampling each group's values on its own."""
    rng, x, y = _rng(), np.asarray(first, float), np.asarray(second, float)
    values = np.empty(resamples)
    for b in range(resamples):
        xs = rng.choice(x, x.size)
        ys = rng.choice(y, y.size)
        greater = (xs[:, None] > ys[None, :]).sum() + 0.5 * (xs[:, None] == ys[None, :]).sum()
        values[b] = greater / (x.size * y.size)
    return float(np.percentile(values, 2.5)), float(np.percentile(values, 97.5))


def paired_difference_interval(first, second, resamples=BOOTSTRAP_RESAMPLES):
    """(mean of first[k] - second[k], 95 % bootstrap percentile interval resampling pairs)."""
    rng = _rng()
    d = np.asarray(first, float) - np.asarray(second, float)
    means = np.array([rng.choice(d, d.size).mean() for _ in range(resamples)])
    return float(d.mean()), float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))
