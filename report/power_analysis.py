#!/usr/bin/python3
"""Power analysis behind the powered campaigns (issue 14; docs/campaigns.md).

For each ordering the thesis claims (SPEC.md sections 3-5, thesis ch. 3.3.1, Tables 4.1 and
4.2) this prints the n per group that gives at least 80 % power at alpha 0.05 for a
two-sided Mann-Whitney U test, from the thesis' own means and standard deviations, and the
power the chosen campaigns (configs/campaigns/experiment_{a,b,c}_powered.yaml) have.

Methods, each printed as its own column:
  t        exact power of a two-sided Welch t-test (noncentral t, Welch-Satterthwaite df,
           equal n per group), smallest n with power >= 0.8
  MW-ARE   the t-test's n divided by the asymptotic relative efficiency of the Mann-Whitney U
           test against the t-test for normal data, 3/pi (n_MW = n_t * pi / 3), and never
           below 4: with 3 per group the smallest two-sided exact p of Mann-Whitney U is
           2/20 = 0.10, so n = 3 can never reach p < 0.05 (n = 4: 2/70 = 0.029)
  MW-sim   simulated: normal data with the thesis' mean and sd (clipped at 0: fitness and
           counts are not negative), scipy.stats.mannwhitneyu two-sided (exact distribution
           for small n, else the normal approximation), power counted as p < 0.05 *in the
           thesis' direction*; the decision column
  MW-sim/2 the same with half the thesis' difference between the means (the same d as twice
           the spread): the sensitivity to a smaller effect at our reduced scale

Levels. The thesis reports one level per experiment (see LEVEL below); the same mean and sd
give the same n at the other level only under the assumption that the spread there equals
the reported one. The table prints both levels and marks which one is reported and which
assumed. At the run level n is evolutionary runs per setup (expensive); at the sample level
n is post-evaluation samples of one best controller per setup (cheap), and a test there
compares two controllers, not two setups.

What the effect sizes assume: the thesis' scale (A: 100 genomes x 10 samples x 3,000 steps x
1,000 generations, 30 runs; B: 100 x 9 x 5,000 x 500, 20 runs; C: 100 x 30 x 5,000 x 500,
30 runs) and the thesis' trial lengths. Our campaigns evolve 1-3 % of that per run; the
effects at our scale are unknown and may be smaller or reversed (thesis Figure 3.3: the
dynamic setup's mean over runs is below the fixed setup's until about generation 400).

Run: /usr/bin/python3 report/power_analysis.py [--reps 4000] [--seed 14]
(about a minute on one core; the numbers are reproducible from the seed).
"""

import argparse
import math

import numpy as np
from scipy import stats

ALPHA = 0.05
POWER = 0.80

# The thesis' claims: (experiment, better, worse, measure, (mean, sd) better, (mean, sd) worse,
# source). Fitness is what the report tests; B's preys are shown as a second measure.
CLAIMS = [
    ("A", "dynamic_h3", "fixed_h6", "fitness", (25.06, 2.27), (23.35, 1.07), "ch. 3.3.1"),
    ("A", "dynamic_h3", "genome_h6", "fitness", (25.06, 2.27), (23.40, 0.88), "ch. 3.3.1"),
    ("B", "collective", "onboard", "fitness", (0.43, 0.24), (0.12, 0.04), "Table 4.1"),
    ("B", "ideal", "collective", "fitness", (0.72, 0.07), (0.43, 0.24), "Table 4.1"),
    ("B", "collective", "onboard", "preys", (5.36, 2.92), (1.61, 0.51), "Table 4.1"),
    ("B", "ideal", "collective", "preys", (8.81, 0.84), (5.36, 2.92), "Table 4.1"),
    ("C", "collective", "onboard", "fitness", (9.65, 1.23), (6.47, 0.64), "Table 4.2"),
    ("C", "ideal", "collective", "fitness", (37.84, 1.65), (9.65, 1.23), "Table 4.2"),
]

# At which level each experiment's values are reported (thesis text; docs/campaigns.md):
#   A: "the best controller in 30 evolutionary runs" (Figure 3.2), sd attributed to "the wide
#      variety of behaviors" across runs: most likely over the 30 runs' best controllers,
#      each post-evaluated on 100 samples; the text is ambiguous.
#   B: "Each boxplot summarizes the results obtained in 900 post-evaluation samples" of the
#      highest-scoring controller (Figure 4.3, Table 4.1).
#   C: "the results of the 100 post-evaluation samples" of the best controller (Table 4.2).
LEVEL = {"A": "runs", "B": "samples", "C": "samples"}

# The chosen campaigns (configs/campaigns/experiment_*_powered.yaml): runs per setup and
# post-evaluation samples per setup's best controller (B: 9 combinations x samples).
CHOSEN = {
    "A": {"runs": 21, "samples": 100},
    "B": {"runs": 9, "samples": 9 * 50},
    "C": {"runs": 5, "samples": 100},
}


def welch_t_power(delta, s1, s2, n, alpha=ALPHA):
    """Exact power of a two-sided Welch t-test, n per group, true difference delta."""
    v1, v2 = s1 * s1 / n, s2 * s2 / n
    se = math.sqrt(v1 + v2)
    df = (v1 + v2) ** 2 / (v1 * v1 / (n - 1) + v2 * v2 / (n - 1))
    ncp = delta / se
    crit = stats.t.ppf(1 - alpha / 2, df)
    return stats.nct.sf(crit, df, ncp) + stats.nct.cdf(-crit, df, ncp)


def n_welch_t(delta, s1, s2, power=POWER):
    n = 2
    while welch_t_power(delta, s1, s2, n) < power:
        n += 1
    return n


def n_mw_are(n_t):
    return max(4, math.ceil(n_t * math.pi / 3))


def mw_power_sim(m1, s1, m2, s2, n, reps, rng):
    """Simulated power of a two-sided Mann-Whitney U test (p < alpha, right direction)."""
    x = np.clip(rng.normal(m1, s1, size=(reps, n)), 0, None)
    y = np.clip(rng.normal(m2, s2, size=(reps, n)), 0, None)
    res = stats.mannwhitneyu(x, y, alternative="two-sided", axis=1)
    right_way = res.statistic > n * n / 2
    return float(np.mean((res.pvalue < ALPHA) & right_way))


def n_mw_sim(m1, s1, m2, s2, reps, seed, power=POWER, n_max=2000):
    """Smallest n per group with simulated power >= power (doubling, then bisection; each n
    is simulated with its own fixed seed, so the answer is reproducible)."""
    def pw(n):
        return mw_power_sim(m1, s1, m2, s2, n, reps, np.random.default_rng([seed, n]))
    lo, hi = 1, 2
    while pw(hi) < power:
        lo, hi = hi, hi * 2
        if hi > n_max:
            return None
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if pw(mid) >= power:
            hi = mid
        else:
            lo = mid
    return hi


def cohen_d(m1, s1, m2, s2):
    return (m1 - m2) / math.sqrt((s1 * s1 + s2 * s2) / 2)


def a12_normal(m1, s1, m2, s2):
    """P(X > Y) for independent normals: the effect the Mann-Whitney U test sees."""
    return float(stats.norm.cdf((m1 - m2) / math.sqrt(s1 * s1 + s2 * s2)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--reps", type=int, default=4000, help="simulated tests per n")
    parser.add_argument("--seed", type=int, default=14)
    args = parser.parse_args()

    print(f"Power analysis: two-sided Mann-Whitney U, alpha {ALPHA}, power >= {POWER:.0%}, "
          f"n per group; simulation {args.reps} tests per n, seed {args.seed}")
    print("Thesis' means and sds; level 'reported' is where the thesis gives them, 'assumed' "
          "uses the same sd at the other level.\n")
    header = (f"{'exp':3} {'ordering':26} {'measure':7} {'thesis better':>13} "
              f"{'thesis worse':>13} {'d':>5} {'A12':>5} {'level':8} {'status':8} "
              f"{'t':>4} {'MW-ARE':>6} {'MW-sim':>6} {'MW-sim/2':>8}")
    print(header)
    print("-" * len(header))
    results = []
    for exp, better, worse, measure, (m1, s1), (m2, s2), source in CLAIMS:
        d = cohen_d(m1, s1, m2, s2)
        a12 = a12_normal(m1, s1, m2, s2)
        n_t = n_welch_t(m1 - m2, s1, s2)
        n_are = n_mw_are(n_t)
        n_sim = n_mw_sim(m1, s1, m2, s2, args.reps, args.seed)
        half = m2 + (m1 - m2) / 2
        n_sim_half = n_mw_sim(half, s1, m2, s2, args.reps, args.seed)
        results.append((exp, better, worse, measure, m1, s1, m2, s2, n_sim, n_sim_half))
        for level in ("runs", "samples"):
            status = "reported" if LEVEL[exp] == level else "assumed"
            print(f"{exp:3} {better + ' > ' + worse:26} {measure:7} "
                  f"{m1:6.2f} ± {s1:4.2f} {m2:6.2f} ± {s2:4.2f} {d:5.2f} {a12:5.2f} "
                  f"{level:8} {status:8} {n_t:4d} {n_are:6d} {n_sim:6d} {n_sim_half:8d}")
    print("\nd: Cohen's d with the pooled sd sqrt((s1^2 + s2^2) / 2); A12: P(better > worse) "
          "for normal data.")
    print("The n of a row is the same at both levels (same mean and sd); what differs is what "
          "n counts: runs per setup, or post-evaluation samples of one best controller.\n")

    print("Power of the chosen campaigns (simulated, same model), at the thesis' effect and "
          "at half of it:")
    header = (f"{'exp':3} {'ordering':26} {'measure':7} {'runs':>4} {'power':>6} "
              f"{'half':>6}   {'samples':>7} {'power':>6} {'half':>6}")
    print(header)
    print("-" * len(header))
    for exp, better, worse, measure, m1, s1, m2, s2, _, _ in results:
        runs, samples = CHOSEN[exp]["runs"], CHOSEN[exp]["samples"]
        half = m2 + (m1 - m2) / 2
        out = []
        for n in (runs, samples):
            for mean in (m1, half):
                rng = np.random.default_rng([args.seed, n])   # the search's draws at this n
                out.append(mw_power_sim(mean, s1, m2, s2, n, args.reps, rng))
        print(f"{exp:3} {better + ' > ' + worse:26} {measure:7} {runs:4d} {out[0]:6.3f} "
              f"{out[1]:6.3f}   {samples:7d} {out[2]:6.3f} {out[3]:6.3f}")
    print("\nruns: the run-level test (each run's post-evaluated mean); samples: the sample-level "
          "test of the two setups' best runs.")


if __name__ == "__main__":
    main()
