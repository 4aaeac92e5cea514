#!/usr/bin/python3
"""The range gap of every dynamic run of an experiment A campaign (issue 28, step 3): for each
run of a dynamic setup, its best genome replayed on post-evaluation samples 0..N-1 of the
replication seeds (the config post_evaluate_runs.py wrote), and the mean over every step of
those trials of the sensor range minus the distance to the closest prey -- thesis Figure 3.4's
gap, 0.112 m for its evolved dynamic controller -- over the whole trial and over the steps in
which a prey sensor reads a prey.

    range_gap_runs.py CAMPAIGN_DIR --replication DIR --out FILE.csv [--samples 10] [--runs 1,2]
                      [--exe BIN]

Run k of setup S is replayed with `BIN replay CAMPAIGN_DIR/S/run_k --config DIR/S/run_k/config.yaml
--sample i --trace ...`. FILE.csv (written whole at the end, and after each run so that an
interrupted call keeps its work; runs already in it are not replayed again):

    setup,run,samples,steps,gap_mean,gap_sd,steps_in_view,gap_in_view_mean,range_mean,
    opening_deg_mean,closest_prey_mean,thesis_gap_m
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

from thesis_values import RANGE_GAP_M  # noqa: E402

COLUMNS = ["setup", "run", "samples", "steps", "gap_mean", "gap_sd", "steps_in_view",
           "gap_in_view_mean", "range_mean", "opening_deg_mean", "closest_prey_mean",
           "thesis_gap_m"]


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def dynamic_runs(campaign_dir):
    """(setup, k, run folder) of every run whose variant is `dynamic` (runs.csv)."""
    return [(r["setup"], int(r["run"]), os.path.join(campaign_dir, r["run_dir"]))
            for r in read_rows(os.path.join(campaign_dir, "runs.csv"))
            if r["scenario"] == "foraging" and r["variant"] == "dynamic"]


def trace_rows(exe, run_dir, config, sample, scratch):
    """The per-step trace of one replayed post-evaluation sample."""
    path = os.path.join(scratch, "trace.csv")
    subprocess.run([exe, "replay", run_dir, "--config", config, "--sample", str(sample),
                    "--trace", path], check=True, stdout=subprocess.DEVNULL)
    return read_rows(path)


def gap_row(setup, k, rows, samples):
    """The run's row of the table from the trace rows of all its samples."""
    prey_columns = [c for c in rows[0] if c.startswith("prey_")]
    gaps = [float(r["range"]) - float(r["closest_prey"]) for r in rows]
    in_view = [float(r["range"]) - float(r["closest_prey"]) for r in rows
               if any(float(r[c]) > 0 for c in prey_columns)]
    return {"setup": setup, "run": k, "samples": samples, "steps": len(rows),
            "gap_mean": repr(statistics.fmean(gaps)), "gap_sd": repr(statistics.stdev(gaps)),
            "steps_in_view": len(in_view),
            "gap_in_view_mean": repr(statistics.fmean(in_view)) if in_view else "",
            "range_mean": repr(statistics.fmean(float(r["range"]) for r in rows)),
            "opening_deg_mean": repr(statistics.fmean(float(r["opening_deg"]) for r in rows)),
            "closest_prey_mean": repr(statistics.fmean(float(r["closest_prey"]) for r in rows)),
            "thesis_gap_m": repr(RANGE_GAP_M)}


def write_table(path, rows):
    with open(path + ".tmp", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(path + ".tmp", path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("campaign_dir")
    parser.add_argument("--replication", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--samples", type=int, default=10)
    parser.add_argument("--runs", default="", help="only these run numbers (1,2,...)")
    parser.add_argument("--exe", default="build/release/swarmsense")
    args = parser.parse_args()
    only = [int(r) for r in args.runs.split(",") if r]
    done = {}
    if os.path.exists(args.out):
        done = {(r["setup"], int(r["run"])): r for r in read_rows(args.out)
                if int(r["samples"]) == args.samples}
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        # each dynamic run: its samples replayed, unless the table has it at this many samples
        for setup, k, run_dir in dynamic_runs(args.campaign_dir):
            if only and k not in only:
                continue
            if (setup, k) not in done:
                config = os.path.join(args.replication, setup, "run_%d" % k, "config.yaml")
                if not os.path.exists(config):
                    raise SystemExit("range_gap_runs: %s: missing (post-evaluate the run with "
                                     "scripts/replication/post_evaluate_runs.py first)" % config)
                trace = []
                for sample in range(args.samples):
                    trace += trace_rows(args.exe, run_dir, config, sample, scratch)
                done[(setup, k)] = gap_row(setup, k, trace, args.samples)
            rows.append(done[(setup, k)])
            write_table(args.out, rows)
    print("range_gap_runs: wrote %s (%d runs)" % (args.out, len(rows)))


if __name__ == "__main__":
    main()
