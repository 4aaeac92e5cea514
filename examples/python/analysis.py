"""A campaign folder to a numpy summary, without pandas: every run's post-evaluation
(its evaluation.csv) gathered per setup.

    /usr/bin/python3 examples/python/analysis.py results/experiment_a_powered --out summary.npz

Reads the campaign's runs.csv (a row per run: setup, run, samples, mean, ..., run_dir) and each
run's evaluation.csv (a row per post-evaluation sample: fitness, then every term). Prints, per
setup, the runs, the samples per run, the mean, median, best and worst of the runs' mean
fitnesses and the mean of every term; with --out, writes them as a .npz of arrays named
"SETUP/run", "SETUP/run_mean" (runs,), "SETUP/fitness" (runs, samples), "SETUP/terms" (runs,
samples, terms) and "SETUP/term_names". Checks what it can: each run's mean recomputed from its
evaluation.csv is runs.csv's `mean` (to 1e-9, relative), and its sample count runs.csv's
`samples`; exits 1 otherwise.
"""
import argparse
import csv
import os
import sys

import numpy as np


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_run(campaign, row):
    """A run's post-evaluation: (fitness (samples,), terms (samples, T), term names)."""
    rows = read_csv(os.path.join(campaign, row["run_dir"], "evaluation.csv"))
    names = [k for k in rows[0] if k not in ("sample", "seed", "fitness", "failed")]
    fitness = np.array([float(r["fitness"]) for r in rows])
    terms = np.array([[float(r[k]) for k in names] for r in rows])
    return fitness, terms, names


def summarize(campaign):
    """Per setup (in runs.csv's order): its arrays, and the problems found."""
    summary, problems = {}, []
    for row in read_csv(os.path.join(campaign, "runs.csv")):
        fitness, terms, names = read_run(campaign, row)
        where = f"{row['run_dir']}/evaluation.csv"
        if len(fitness) != int(row["samples"]):
            problems.append(f"{where}: {len(fitness)} samples, runs.csv says {row['samples']}")
        mean = float(fitness.mean())
        if abs(mean - float(row["mean"])) > 1e-9 * max(1.0, abs(mean)):
            problems.append(f"{where}: mean fitness {mean!r}, runs.csv says {row['mean']}")
        s = summary.setdefault(row["setup"], {"run": [], "fitness": [], "terms": [], "term_names": names})
        s["run"].append(int(row["run"]))
        s["fitness"].append(fitness)
        s["terms"].append(terms)
    for s in summary.values():
        s["run"] = np.array(s["run"])
        s["fitness"] = np.stack(s["fitness"])
        s["terms"] = np.stack(s["terms"])
        s["run_mean"] = s["fitness"].mean(axis=1)
        s["term_names"] = np.array(s["term_names"])
    return summary, problems


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("campaign", help="a campaign folder, e.g. results/experiment_a_powered")
    p.add_argument("--out", help="write the arrays to this .npz file")
    args = p.parse_args()
    if not os.path.isfile(os.path.join(args.campaign, "runs.csv")):
        print(f"analysis: {args.campaign}: no runs.csv (a campaign folder has one)", file=sys.stderr)
        return 2
    summary, problems = summarize(args.campaign)
    for setup, s in summary.items():
        m = s["run_mean"]
        print(f"{setup}: {len(m)} runs x {s['fitness'].shape[1]} samples; mean fitness of the runs: "
              f"mean {m.mean():.6g}  median {np.median(m):.6g}  best {m.max():.6g} (run "
              f"{s['run'][np.argmax(m)]})  worst {m.min():.6g}")
        terms = s["terms"].mean(axis=(0, 1))
        print("  " + "  ".join(f"{n} {v:.4g}" for n, v in zip(s["term_names"], terms)))
    if args.out:
        arrays = {f"{setup}/{key}": value for setup, s in summary.items() for key, value in s.items()}
        tmp = args.out + ".partial.npz"  # written whole, then renamed
        np.savez(tmp, **arrays)
        os.replace(tmp, args.out)
        print(f"wrote {args.out}")
    for problem in problems:
        print(f"analysis: {problem}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
