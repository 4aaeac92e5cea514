#!/usr/bin/python3
"""The replication's tables (issue 28; design in docs/campaigns.md, "The replication at the
thesis' level") from the runs.csv files that scripts/replication/post_evaluate_runs.py wrote:

    replication_tables.py claims REPLICATION_DIR        -> REPLICATION_DIR/setups.csv, claims.csv
    replication_tables.py departures PROTOCOL_DIR REPLICATION_DIR
                                                        -> PROTOCOL_DIR/departures.csv

REPLICATION_DIR holds experiment_a, experiment_b, experiment_c (each a runs.csv); PROTOCOL_DIR
one folder per departure (post-hoc variants a_*, b_*, c_* and pilots pilot_*, each a runs.csv).
Every table is also printed as markdown. Each file is written whole (temporary file, rename).
"""

import sys

sys.dont_write_bytecode = True

import csv  # noqa: E402
import math  # noqa: E402
import os  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from replication_stats import a12_interval, holm, paired_difference_interval, wilcoxon_p  # noqa: E402
from report_stats import mann_whitney, mean_sd  # noqa: E402
from thesis_values import RESULTS  # noqa: E402

# experiment folder -> (scenario, task term, {setup: (variant, hidden)}, claims (better, worse))
EXPERIMENTS = {
    "experiment_a": ("foraging", "preys",
                     {"dynamic_h3": ("dynamic", "3"), "fixed_h6": ("fixed", "6"),
                      "genome_h6": ("genome", "6")},
                     [("dynamic_h3", "fixed_h6"), ("dynamic_h3", "genome_h6")]),
    "experiment_b": ("predator_prey", "preys",
                     {"collective": ("collective", None), "onboard": ("onboard", None),
                      "ideal": ("ideal", None)},
                     [("collective", "onboard"), ("ideal", "collective")]),
    "experiment_c": ("nest_foraging", "foraged",
                     {"collective": ("collective", None), "onboard": ("onboard", None),
                      "ideal": ("ideal", None)},
                     [("collective", "onboard"), ("ideal", "collective")]),
}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_table(path, rows):
    """Writes `rows` (dicts with the same keys) as CSV, whole, and prints them as markdown."""
    if not rows:
        raise SystemExit("replication_tables: nothing to write into %s: no runs.csv found beside "
                         "it (docs/campaigns.md, 'The replication at the thesis' level')" % path)
    with open(path + ".tmp", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(path + ".tmp", path)
    keys = list(rows[0].keys())
    print("\n%s\n\n| %s |\n|%s" % (path, " | ".join(keys), "---|" * len(keys)))
    for row in rows:
        print("| %s |" % " | ".join(short(row[k]) for k in keys))


def short(value):
    """A number with 4 significant digits for the markdown (files keep full precision)."""
    if isinstance(value, float):
        return "" if math.isnan(value) else "%.4g" % value
    return str(value)


def runs_by_setup(runs_csv, column="mean"):
    """{setup: {run: value}} of a runs.csv."""
    table = {}
    for row in read_rows(runs_csv):
        table.setdefault(row["setup"], {})[int(row["run"])] = float(row[column])
    return table


def thesis(scenario, variant, hidden):
    return RESULTS.get((scenario, variant, hidden)) or RESULTS.get((scenario, variant, None))


def setup_rows(name, folder):
    """One row per setup: our run-level mean +- sd beside the thesis'."""
    scenario, term, setups, _ = EXPERIMENTS[name]
    fitness = runs_by_setup(os.path.join(folder, "runs.csv"))
    task = runs_by_setup(os.path.join(folder, "runs.csv"), term + "_mean")
    rows = []
    for setup, (variant, hidden) in setups.items():
        mean, sd = mean_sd(list(fitness[setup].values()))
        task_mean, task_sd = mean_sd(list(task[setup].values()))
        t = thesis(scenario, variant, hidden)
        thesis_task = t["task"] or t["fitness"]
        rows.append({"experiment": name, "setup": setup, "runs": len(fitness[setup]),
                     "fitness_mean": mean, "fitness_sd": sd, "task": term,
                     "task_mean": task_mean, "task_sd": task_sd,
                     "thesis_fitness_mean": t["fitness"][0], "thesis_fitness_sd": t["fitness"][1],
                     "thesis_task_mean": thesis_task[0], "thesis_task_sd": thesis_task[1],
                     "task_percent_of_thesis": 100 * task_mean / thesis_task[0]})
    return rows


def claim_rows(name, folder):
    """One row per claim of the experiment, Holm-corrected within the experiment's family."""
    _, _, _, claims = EXPERIMENTS[name]
    fitness = runs_by_setup(os.path.join(folder, "runs.csv"))
    rows = []
    for better, worse in claims:
        paired = sorted(set(fitness[better]) & set(fitness[worse]))
        x = [fitness[better][k] for k in paired]
        y = [fitness[worse][k] for k in paired]
        mw = mann_whitney(list(fitness[better].values()), list(fitness[worse].values()))
        low, high = a12_interval(list(fitness[better].values()), list(fitness[worse].values()))
        diff, diff_low, diff_high = paired_difference_interval(x, y)
        rows.append({"experiment": name, "claim": "%s > %s" % (better, worse),
                     "pairs": len(paired), "better_mean": mean_sd(x)[0],
                     "worse_mean": mean_sd(y)[0], "wilcoxon_p": wilcoxon_p(x, y),
                     "mw_u": mw["u"], "mw_p": mw["p"], "a12": mw["a12"], "a12_low": low,
                     "a12_high": high, "mean_difference": diff, "difference_low": diff_low,
                     "difference_high": diff_high})
    for test in ("wilcoxon_p", "mw_p"):
        for row, adjusted in zip(rows, holm([r[test] for r in rows])):
            row[test + "_holm"] = adjusted
    # the design's rule: the paired test decides; the unpaired one is reported beside it
    for row in rows:
        row["holds"] = "yes" if row["wilcoxon_p_holm"] < 0.05 and row["mean_difference"] > 0 \
            else "no"
        row["holds_mw"] = "yes" if row["mw_p_holm"] < 0.05 and row["a12"] > 0.5 else "no"
    return rows


def claims(replication_dir):
    setups, claims_ = [], []
    for name in EXPERIMENTS:
        folder = os.path.join(replication_dir, name)
        if os.path.exists(os.path.join(folder, "runs.csv")):
            setups += setup_rows(name, folder)
            claims_ += claim_rows(name, folder)
    write_table(os.path.join(replication_dir, "setups.csv"), setups)
    write_table(os.path.join(replication_dir, "claims.csv"), claims_)


# post-hoc variant folder -> (experiment, departure); pilots: pilot_<x>_<departure...>
POST_HOC = {
    "a_stop_while_picking": ("experiment_a", "stop_while_picking"),
    "a_output_accumulation": ("experiment_a", "output_accumulation"),
    "b_exact_triangulation": ("experiment_b", "exact_triangulation"),
    "b_unlimited_communication": ("experiment_b", "communication_range"),
    "b_original_collective": ("experiment_b", "exact_triangulation+communication_range"),
    "b_output_accumulation": ("experiment_b", "output_accumulation"),
    "c_output_accumulation": ("experiment_c", "output_accumulation"),
}
PILOTS = {
    "pilot_a_stop_while_picking": ("experiment_a", "stop_while_picking"),
    "pilot_a_output_accumulation": ("experiment_a", "output_accumulation"),
    "pilot_b_trial_500s": ("experiment_b", "trial_length"),
    "pilot_c_samples_30": ("experiment_c", "samples"),
}


def baseline_over_samples(replication_dir, experiment, setup, run, samples):
    """A run's baseline mean over its first `samples` post-evaluation samples (step 1's)."""
    path = os.path.join(replication_dir, experiment, setup, "run_%d" % run, "evaluation.csv")
    rows = [r for r in read_rows(path) if int(r["sample"]) < samples and r["failed"] == "0"]
    return mean_sd([float(r["fitness"]) for r in rows])[0]


def departure_row(experiment, departure, setup, level, baseline, variant, p):
    return {"experiment": experiment, "departure": departure, "setup": setup, "level": level,
            "n_baseline": len(baseline), "n_variant": len(variant),
            "baseline_mean": mean_sd(baseline)[0], "variant_mean": mean_sd(variant)[0],
            "p": p, "a12": mann_whitney(variant, baseline)["a12"]}


def departures(protocol_dir, replication_dir):
    rows = []
    # post-hoc: each run against itself on the same samples (Wilcoxon over the runs)
    for folder, (experiment, departure) in POST_HOC.items():
        path = os.path.join(protocol_dir, folder, "runs.csv")
        if not os.path.exists(path):
            continue
        for setup, runs in runs_by_setup(path).items():
            samples = {int(r["run"]): int(r["samples"]) for r in read_rows(path)
                       if r["setup"] == setup}
            order = sorted(runs)
            variant = [runs[k] for k in order]
            baseline = [baseline_over_samples(replication_dir, experiment, setup, k, samples[k])
                        for k in order]
            rows.append(departure_row(experiment, departure, setup, "runs_paired", baseline,
                                      variant, wilcoxon_p(variant, baseline)))
    # pilots: the re-evolved runs against all of the baseline campaign's runs (Mann-Whitney)
    for folder, (experiment, departure) in PILOTS.items():
        path = os.path.join(protocol_dir, folder, "runs.csv")
        if not os.path.exists(path):
            continue
        base = runs_by_setup(os.path.join(replication_dir, experiment, "runs.csv"))
        for setup, runs in runs_by_setup(path).items():
            variant, baseline = list(runs.values()), list(base[setup].values())
            rows.append(departure_row(experiment, departure, setup, "runs", baseline, variant,
                                      mann_whitney(variant, baseline)["p"]))
    write_table(os.path.join(protocol_dir, "departures.csv"), rows)


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "claims":
        claims(sys.argv[2])
    elif len(sys.argv) == 4 and sys.argv[1] == "departures":
        departures(sys.argv[2], sys.argv[3])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main()
