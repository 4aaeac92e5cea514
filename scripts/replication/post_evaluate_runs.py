#!/usr/bin/python3
"""Post-evaluates the best genome of every run of a campaign folder in a variant of the run's
own config (issue 28): at the thesis' trial length, on replication seeds that evolution and
selection never saw, and with departures from the original code switched on or off.

    post_evaluate_runs.py CAMPAIGN_DIR OUT_DIR [--setups a,b] [--runs 1,2,..] [--samples N]
                          [--set KEY=VALUE ...] [--seed-base 10000] [--threads 2] [--exe BIN]

For run k of setup S it writes OUT_DIR/S/run_k/config.yaml (CAMPAIGN_DIR/S/run_k/config.yaml
with every --set applied and `seed: SEED_BASE + k`), then runs

    BIN evaluate CAMPAIGN_DIR/S/run_k --config OUT_DIR/S/run_k/config.yaml --samples N
        --threads T --out OUT_DIR/S/run_k/evaluation.csv

so sample i of run k has the seed PostEvaluationSeed(SEED_BASE + k, i) in every setup and every
variant: run k of every setup is paired, and a variant is paired with its baseline sample by
sample (`swarmsense replay CAMPAIGN_DIR/S/run_k --config OUT_DIR/S/run_k/config.yaml --sample
i` re-runs sample i). The post-evaluation stream is one evolution never draws from, and no
campaign used a master seed above 1000, so these seeds were never seen by evolution or by the
choice of a best run. A run whose evaluation.csv exists with the same config is skipped, so a
re-run after an interruption goes on where it stopped. Finally OUT_DIR/runs.csv gets one row
per run: setup,run,seed,samples,failed,mean,sd (over the run's samples) and, for scenarios with
several conditions, the mean per condition.
"""

import sys

sys.dont_write_bytecode = True

import argparse  # noqa: E402
import csv  # noqa: E402
import os  # noqa: E402
import re  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402

SEED_BASE = 10000


def set_key(text, dotted, value):
    """`text` (a config.yaml as swarmsense writes it: two-space indents) with KEY set to VALUE;
    KEY is `top` or `section.key`; a missing key or section is added."""
    parts = dotted.split(".")
    lines = text.split("\n")
    if len(parts) == 1:
        for i, line in enumerate(lines):
            if re.match(r"^%s:" % re.escape(parts[0]), line):
                lines[i] = "%s: %s" % (parts[0], value)
                return "\n".join(lines)
        return text.rstrip("\n") + "\n%s: %s\n" % (parts[0], value)
    if len(parts) != 2:
        raise SystemExit("post_evaluate_runs: --set %s: only KEY or SECTION.KEY" % dotted)
    section, key = parts
    start = next((i for i, line in enumerate(lines) if line == section + ":"), None)
    if start is None:
        return text.rstrip("\n") + "\n%s:\n  %s: %s\n" % (section, key, value)
    end = start + 1
    while end < len(lines) and lines[end].startswith("  "):
        if re.match(r"^  %s:" % re.escape(key), lines[end]):
            lines[end] = "  %s: %s" % (key, value)
            return "\n".join(lines)
        end += 1
    lines.insert(start + 1, "  %s: %s" % (key, value))
    return "\n".join(lines)


def variant_config(run_dir, sets, seed):
    """The run's config with every (key, value) of `sets` applied and the given master seed."""
    with open(os.path.join(run_dir, "config.yaml")) as f:
        text = f.read()
    for key, value in sets:
        text = set_key(text, key, value)
    return set_key(text, "seed", str(seed))


def write_if_changed(path, text):
    """Writes `text` to `path` (via a temporary file) unless it holds it already; True if it
    did not hold it."""
    if os.path.exists(path):
        with open(path) as f:
            if f.read() == text:
                return False
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)
    return True


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run_folders(campaign_dir, setups, runs):
    """(setup, k, folder) of every run of the campaign, in setups.csv's order."""
    found = []
    for row in read_rows(os.path.join(campaign_dir, "runs.csv")):
        setup, k = row["setup"], int(row["run"])
        if (setups and setup not in setups) or (runs and k not in runs):
            continue
        found.append((setup, k, os.path.join(campaign_dir, row["run_dir"])))
    if not found:
        raise SystemExit("post_evaluate_runs: %s/runs.csv: no run matches" % campaign_dir)
    return found


def conditions_of(config_text):
    """The number of conditions of a config (predator_prey: robots x preys combinations)."""
    robots = re.search(r"^  robots: \[(.*)\]$", config_text, re.M)
    preys = re.search(r"^  preys: \[(.*)\]$", config_text, re.M)
    if robots and preys and "combinations:" in config_text:
        return len(robots.group(1).split(",")) * len(preys.group(1).split(","))
    return 1


def summary_row(setup, k, seed, csv_path, conditions):
    """One runs.csv row: the run's mean and sd over its samples, and per condition."""
    rows = read_rows(csv_path)
    ok = [r for r in rows if r["failed"] == "0"]
    fitness = [float(r["fitness"]) for r in ok]
    row = {"setup": setup, "run": k, "seed": seed, "samples": len(rows),
           "failed": len(rows) - len(ok), "mean": repr(statistics.fmean(fitness)),
           "sd": repr(statistics.stdev(fitness)) if len(fitness) > 1 else "0"}
    for term in [c for c in rows[0] if c not in ("sample", "seed", "fitness", "failed")]:
        row[term + "_mean"] = repr(statistics.fmean(float(r[term]) for r in ok))
    if conditions > 1:
        for c in range(conditions):
            values = [float(r["fitness"]) for r in ok if int(r["sample"]) % conditions == c]
            row["condition_%d_mean" % c] = repr(statistics.fmean(values))
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("campaign_dir")
    parser.add_argument("out_dir")
    parser.add_argument("--setups", default="")
    parser.add_argument("--runs", default="")
    parser.add_argument("--samples", type=int, default=100, help="per condition")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--seed-base", type=int, default=SEED_BASE)
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--exe", default="build/release/swarmsense")
    args = parser.parse_args()
    sets = []
    for item in args.set:
        if "=" not in item:
            raise SystemExit("post_evaluate_runs: --set %s: expected KEY=VALUE" % item)
        sets.append(tuple(item.split("=", 1)))
    setups = [s for s in args.setups.split(",") if s]
    runs = [int(r) for r in args.runs.split(",") if r]
    rows = []
    # each run: its variant config, then its evaluation unless done with that config
    for setup, k, run_dir in run_folders(args.campaign_dir, setups, runs):
        out = os.path.join(args.out_dir, setup, "run_%d" % k)
        seed = args.seed_base + k
        text = variant_config(run_dir, sets, seed)
        config_path = os.path.join(out, "config.yaml")
        csv_path = os.path.join(out, "evaluation.csv")
        if write_if_changed(config_path, text) or not os.path.exists(csv_path):
            print("post_evaluate_runs: %s run %d -> %s" % (setup, k, out), flush=True)
            subprocess.run([args.exe, "evaluate", run_dir, "--config", config_path,
                            "--samples", str(args.samples), "--threads", str(args.threads),
                            "--out", csv_path], check=True, stdout=subprocess.DEVNULL)
        rows.append(summary_row(setup, k, seed, csv_path, conditions_of(text)))
    # the table of runs, written whole
    path = os.path.join(args.out_dir, "runs.csv")
    with open(path + ".tmp", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(path + ".tmp", path)
    print("post_evaluate_runs: wrote %s (%d runs)" % (path, len(rows)))


if __name__ == "__main__":
    main()
