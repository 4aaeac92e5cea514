#!/usr/bin/python3
"""Runs per setup for the confirmatory campaigns of B and C (issue 28, step 4; design in
docs/campaigns.md, "Step 4: the confirmatory campaigns for B and C").

The effect sizes are step 1's, measured at the level and with the protocol the confirmatory
campaigns will use (results/replication/experiment_{b,c}/runs.csv: every run's mean fitness
over its post-evaluation at the thesis' trial length; run k of each setup shares seed k, so
the setups are paired by run). For each claim, the smallest number of run pairs n whose
simulated power reaches 0.8 for the confirmatory test, which is step 1's: the exact
two-sided Wilcoxon signed-rank test over the pairs, p < alpha in the claim's direction, with
alpha the Holm level of the claim within its family of two (0.025 for the claim tested
first; the conservative choice, since Holm's second step is tested at 0.05 only if the first
holds).

Two ways to simulate the data, each printed:
  bootstrap  n pairs drawn with replacement from step 1's observed pairs (the observed
             differences' shape, skew included; optimistic when few pairs were observed,
             since it never draws a pair worse than one seen)
  normal     each setup's run means drawn from a normal with step 1's mean and sd, clipped at
             0 (fitness is not negative), the two setups independent (pessimistic: step 1's
             pairs are positively correlated, which a paired test gains from)

Run: /usr/bin/python3 report/confirmatory_power.py [--replication results/replication]
[--reps 2000] [--seed 28]   (prints a table; about a minute on one core; reproducible from
the seed: each n is simulated with its own generator, seeded [seed, claim, n]).
"""

import argparse
import csv
import math
import os
import warnings

import numpy as np
from scipy import stats

POWER = 0.8
FAMILY_ALPHA = 0.05
CLAIMS = [  # experiment, better setup, worse setup, the pairs the confirmatory campaigns have
    ("experiment_b", "collective", "onboard", 21),
    ("experiment_b", "ideal", "collective", 12),
    ("experiment_c", "collective", "onboard", 21),
    ("experiment_c", "ideal", "collective", 12),
]


def run_means(replication_dir, experiment):
    """{setup: {run: mean fitness}} from runs.csv of one experiment."""
    means = {}
    with open(os.path.join(replication_dir, experiment, "runs.csv"), newline="") as f:
        for row in csv.DictReader(f):
            means.setdefault(row["setup"], {})[int(row["run"])] = float(row["mean"])
    return means


def paired(means, better, worse):
    """Two aligned arrays over the runs both setups have."""
    runs = sorted(set(means[better]) & set(means[worse]))
    return (np.array([means[better][k] for k in runs]), np.array([means[worse][k] for k in runs]))


def wilcoxon_rejects(x, y, alpha):
    """Exact two-sided Wilcoxon signed-rank over pairs rejects at alpha in x > y's direction."""
    d = x - y
    if np.all(d == 0):
        return False
    res = stats.wilcoxon(x, y, alternative="two-sided")
    return res.pvalue < alpha and np.median(d) > 0


def power(draw, n, reps, rng, alpha):
    """Fraction of reps simulated data sets of n pairs on which the test rejects."""
    hits = 0
    for _ in range(reps):
        x, y = draw(n, rng)
        hits += wilcoxon_rejects(x, y, alpha)
    return hits / reps


def bootstrap_draw(x, y):
    def draw(n, rng):
        idx = rng.integers(0, len(x), size=n)
        return x[idx], y[idx]
    return draw


def normal_draw(x, y):
    mx, sx, my, sy = x.mean(), x.std(ddof=1), y.mean(), y.std(ddof=1)

    def draw(n, rng):
        return (np.clip(rng.normal(mx, sx, n), 0, None), np.clip(rng.normal(my, sy, n), 0, None))
    return draw


def smallest_n(draw, reps, seed, claim_index, alpha, n_max=200):
    """Smallest n in 6..n_max with power >= POWER (a linear scan upwards from 6, in steps of 1;
    power is not exactly monotone in n under simulation noise, so the first n that reaches it
    is reported, with its power)."""
    for n in range(6, n_max + 1):
        p = power(draw, n, reps, np.random.default_rng([seed, claim_index, n]), alpha)
        if p >= POWER:
            return n, p
    return None, math.nan


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--replication", default="results/replication")
    parser.add_argument("--reps", type=int, default=2000)
    parser.add_argument("--seed", type=int, default=28)
    args = parser.parse_args()

    alpha = FAMILY_ALPHA / 2
    # bootstrap draws repeat pairs, so ties make scipy fall back to the normal approximation
    warnings.filterwarnings("ignore", category=UserWarning)
    print(f"power {POWER}, exact two-sided Wilcoxon signed-rank over run pairs at alpha {alpha}"
          f" (Holm's first step), {args.reps} simulated data sets per n")
    print("claim,observed_pairs,d_paired,n_bootstrap,power_bootstrap,n_normal,power_normal,"
          "planned_pairs,planned_power_bootstrap,planned_power_normal")
    for i, (experiment, better, worse, planned) in enumerate(CLAIMS):
        x, y = paired(run_means(args.replication, experiment), better, worse)
        d = x - y
        d_paired = d.mean() / d.std(ddof=1)
        nb, pb = smallest_n(bootstrap_draw(x, y), args.reps, args.seed, i, alpha)
        nn, pn = smallest_n(normal_draw(x, y), args.reps, args.seed, i, alpha)
        planned_b, planned_n = (
            power(draw, planned, args.reps, np.random.default_rng([args.seed, i, planned]), alpha)
            for draw in (bootstrap_draw(x, y), normal_draw(x, y)))
        print(f"{experiment} {better} > {worse},{len(x)},{d_paired:.2f},{nb},{pb:.3f},{nn},{pn:.3f},"
              f"{planned},{planned_b:.3f},{planned_n:.3f}")


if __name__ == "__main__":
    main()
