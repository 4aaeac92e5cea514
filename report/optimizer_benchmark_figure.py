"""The optimizer benchmark's figure and summary (scripts/optimizer-benchmark.sh, issue 16).

Rows are those of benchmark.csv: experiment, algorithm, evaluations, seeds, median, q1, q3 of
the post-evaluated fitness of each run's best genome so far. `draw` plots, per experiment, the
median over seeds (band: quartiles) against the evaluations used; `summary` says, per
experiment, the GA's final median and the fewest evaluations at which each algorithm's median
reaches it. The benchmark script and `swarmsense report` (a campaign folder holding
optimizer_benchmark.csv) both use them.
"""

import csv
import io
import os

from atomic_files import write_atomically

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TITLES = {"a": "experiment A (foraging, dynamic sensors)",
          "b": "experiment B (predator_prey, collective sensors)"}
COLUMNS = ["experiment", "algorithm", "evaluations", "seeds", "median", "q1", "q3"]


def read_rows(path):
    """benchmark.csv's rows, numbers as numbers."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        row["evaluations"], row["seeds"] = int(row["evaluations"]), int(row["seeds"])
        for key in ("median", "q1", "q3"):
            row[key] = float(row[key])
    return rows


def write_rows(path, rows):
    """benchmark.csv, whole or not at all."""
    text = io.StringIO()
    writer = csv.writer(text)
    writer.writerow(COLUMNS)
    writer.writerows([[row[c] for c in COLUMNS] for row in rows])
    write_atomically(path, text.getvalue())


def _curves(rows, experiment):
    """{algorithm: [row, ...] by evaluations} of one experiment."""
    curves = {}
    for row in rows:
        if row["experiment"] == experiment:
            curves.setdefault(row["algorithm"], []).append(row)
    return {a: sorted(points, key=lambda r: r["evaluations"]) for a, points in sorted(curves.items())}


def _experiments(rows):
    return sorted({row["experiment"] for row in rows})


def summary(rows):
    """Lines: per experiment the GA's final median, then when each algorithm reaches it."""
    lines = []
    for experiment in _experiments(rows):
        curves = _curves(rows, experiment)
        if "ga" not in curves:
            continue
        last = curves["ga"][-1]
        lines.append("%s: GA final median %.6g after %d evaluations" %
                     (experiment, last["median"], last["evaluations"]))
        for algorithm, points in curves.items():
            reached = [p["evaluations"] for p in points if p["median"] >= last["median"]]
            lines.append("  %s: %s" % (algorithm, "reaches it after %d evaluations (%.2f of the "
                                       "GA's)" % (reached[0], reached[0] / last["evaluations"])
                                       if reached else "does not reach it"))
    return lines


def draw(rows, out_dir, name="optimizer_benchmark", formats=("png", "svg")):
    """NAME.png (and .svg) in out_dir: one panel per experiment; returns NAME."""
    experiments = _experiments(rows)
    fig, axes = plt.subplots(1, len(experiments), figsize=(6.5 * len(experiments), 4.6),
                             squeeze=False)
    for ax, experiment in zip(axes[0], experiments):
        curves = _curves(rows, experiment)
        for algorithm, points in curves.items():
            x = [p["evaluations"] for p in points]
            line, = ax.plot(x, [p["median"] for p in points], marker="o", markersize=3,
                            label="%s (%d seeds)" % (algorithm, points[0]["seeds"]))
            ax.fill_between(x, [p["q1"] for p in points], [p["q3"] for p in points],
                            color=line.get_color(), alpha=0.15)
        if "ga" in curves:  # the target: the GA's final median
            ax.axhline(curves["ga"][-1]["median"], color="grey", linestyle="--", linewidth=0.8)
        ax.set_title(TITLES.get(experiment, experiment), fontsize=9)
        ax.set_xlabel("evaluations (trials) used")
        ax.set_ylabel("post-evaluated fitness of the best genome so far\n(median over seeds, "
                      "band: quartiles)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    for ext in formats:
        path = os.path.join(out_dir, name + "." + ext)
        tmp = path + ".tmp." + ext
        fig.savefig(tmp, dpi=120, metadata={"Date": None} if ext == "svg" else {"Software": None})
        os.replace(tmp, path)
    plt.close(fig)
    return name
