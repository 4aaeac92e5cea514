#!/usr/bin/python3
"""Experiment A at 1,000 generations (issue 28, step 5; design in docs/campaigns.md): per
generation, the fitness of the best genome, the range gap of the dynamic runs' best genome, and
the genome-encoded range and opening, then the two pre-registered questions.

    a_long_tracking.py CAMPAIGN_DIR --replication DIR --out DIR [--every 10] [--exe BIN]

For run k of a dynamic setup, generation g's best genome (CAMPAIGN_DIR/S/run_k/genomes/
gen_<g>.txt) is replayed on post-evaluation sample 0 of the replication seeds (DIR/S/run_k/
config.yaml, written by scripts/replication/post_evaluate_runs.py) for every `every`-th
generation and the last; the gap is the mean of range minus the distance to the closest prey
over the trial. For a genome-encoded setup the range and opening are read off the genome's
last two genes (SPEC: range = (g_last + 10) / 20 * 3 m, opening = (g_second_last + 10) / 20 *
90 deg). Writes OUT/tracking.csv (setup,run,generation,best_fitness,gap_m,range_m,opening_deg;
empty where a setup has no such value) and OUT/questions.csv, each written whole; runs whose
rows are already in tracking.csv are not replayed again.
"""

import sys

sys.dont_write_bytecode = True

import argparse  # noqa: E402
import csv  # noqa: E402
import os  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from replication_stats import BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED  # noqa: E402

COLUMNS = ["setup", "run", "generation", "best_fitness", "gap_m", "range_m", "opening_deg"]


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_rows(path, columns, rows):
    with open(path + ".tmp", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(path + ".tmp", path)


def genes(path):
    """The genes of a genome file: after its `genes: N` line, one `index value  # name` per
    line (src/evolution/genome.h)."""
    values, started = [], False
    with open(path) as f:
        for line in f:
            if started:
                fields = line.split("#", 1)[0].split()
                if len(fields) == 2:
                    values.append(float(fields[1]))
            elif line.startswith("genes:"):
                started = True
    return values


def gap_of(exe, run_dir, genome, config, scratch):
    """Mean of range - closest prey over sample 0 of `genome` replayed in `config`."""
    trace = os.path.join(scratch, "trace.csv")
    subprocess.run([exe, "replay", run_dir, "--genome", genome, "--config", config, "--sample",
                    "0", "--trace", trace], check=True, stdout=subprocess.DEVNULL)
    rows = read_rows(trace)
    return statistics.fmean(float(r["range"]) - float(r["closest_prey"]) for r in rows)


def run_rows(exe, setup, variant, k, run_dir, config, every, scratch):
    """The run's tracking rows, every `every`-th generation and the last."""
    best = {int(r["generation"]): r["best"] for r in
            read_rows(os.path.join(run_dir, "generations.csv"))}
    last = max(best)
    rows = []
    for g in sorted(best):
        if g % every and g != last:
            continue
        genome = os.path.join(run_dir, "genomes", "gen_%06d.txt" % g)
        row = {"setup": setup, "run": k, "generation": g, "best_fitness": best[g],
               "gap_m": "", "range_m": "", "opening_deg": ""}
        if variant == "dynamic":
            row["gap_m"] = repr(gap_of(exe, run_dir, genome, config, scratch))
        elif variant == "genome":
            values = genes(genome)
            row["range_m"] = repr((values[-1] + 10) / 20 * 3)
            row["opening_deg"] = repr((values[-2] + 10) / 20 * 90)
        rows.append(row)
    return rows


def bootstrap_mean_interval(values):
    import numpy as np
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    x = np.asarray(values, float)
    means = [rng.choice(x, x.size).mean() for _ in range(BOOTSTRAP_RESAMPLES)]
    return float(np.percentile(means, 2.5)), float(np.percentile(means, 97.5))


def questions(rows):
    """The design's two questions: does the gap fall from generation 150 to the last (one-sided
    Wilcoxon over the dynamic runs), and where is the genome-encoded opening at both."""
    from scipy import stats
    out = []
    by = {}
    for r in rows:
        by.setdefault(r["setup"], {}).setdefault(int(r["run"]), {})[int(r["generation"])] = r
    for setup, runs in by.items():
        for column in ("gap_m", "range_m", "opening_deg"):
            if not all(runs[k][150][column] for k in runs):
                continue
            last = min(max(runs[k]) for k in runs)  # the last generation every run reached
            at150 = [float(runs[k][150][column]) for k in sorted(runs)]
            atlast = [float(runs[k][last][column]) for k in sorted(runs)]
            row = {"setup": setup, "measure": column, "runs": len(runs),
                   "generation_a": 150, "mean_a": statistics.fmean(at150),
                   "generation_b": last, "mean_b": statistics.fmean(atlast),
                   "ci_b_low": "", "ci_b_high": "", "wilcoxon_p_one_sided_fall": ""}
            row["ci_b_low"], row["ci_b_high"] = bootstrap_mean_interval(atlast)
            if column == "gap_m":
                row["wilcoxon_p_one_sided_fall"] = float(
                    stats.wilcoxon(atlast, at150, alternative="less").pvalue)
            out.append(row)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("campaign_dir")
    parser.add_argument("--replication", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--every", type=int, default=10)
    parser.add_argument("--exe", default="build/release/swarmsense")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    path = os.path.join(args.out, "tracking.csv")
    done = read_rows(path) if os.path.exists(path) else []
    have = {(r["setup"], int(r["run"])) for r in done}
    rows = list(done)
    with tempfile.TemporaryDirectory() as scratch:
        # each run not yet tracked: its generations, then the table so far
        for r in read_rows(os.path.join(args.campaign_dir, "runs.csv")):
            setup, k = r["setup"], int(r["run"])
            if (setup, k) in have:
                continue
            config = os.path.join(args.replication, setup, "run_%d" % k, "config.yaml")
            rows += run_rows(args.exe, setup, r["variant"], k,
                             os.path.join(args.campaign_dir, r["run_dir"]), config,
                             args.every, scratch)
            write_rows(path, COLUMNS, rows)
    answers = questions(rows)
    write_rows(os.path.join(args.out, "questions.csv"), list(answers[0].keys()), answers)
    print("a_long_tracking: wrote %s and questions.csv" % path)


if __name__ == "__main__":
    main()
