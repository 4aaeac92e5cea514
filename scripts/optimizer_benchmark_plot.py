"""The optimizer benchmark's numbers and figure (scripts/optimizer-benchmark.sh).

    python3 scripts/optimizer_benchmark_plot.py OUT_DIR EVERY

Reads OUT_DIR/{a,b}/ALGORITHM/seedN/{generations.csv, post/gen_NNNNNN.csv}; writes
OUT_DIR/benchmark.csv (experiment, algorithm, evaluations, seeds, median, q1, q3 of the
post-evaluated fitness of the best genome so far), OUT_DIR/benchmark_summary.txt (per
experiment: the GA's final median, and per algorithm the fewest evaluations at which its median
reaches it) and OUT_DIR/benchmark.png.
"""

import csv
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TITLES = {"a": "experiment A (foraging, dynamic sensors)",
          "b": "experiment B (predator_prey, collective sensors)"}


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run_curve(run, every):
    """[(evaluations, post-evaluated mean fitness of the best genome so far)] of one run."""
    curve, best, best_at = [], None, None
    generations = read_rows(os.path.join(run, "generations.csv"))
    for row in generations:
        g = int(row["generation"])
        if best is None or float(row["best"]) > best:
            best, best_at = float(row["best"]), g
        if (g + 1) % every and g + 1 != len(generations):
            continue
        post = os.path.join(run, "post", "gen_%06d.csv" % best_at)
        fitness = [float(r["fitness"]) for r in read_rows(post)]
        curve.append((int(row["evaluations"]), statistics.fmean(fitness)))
    return curve


def quartiles(values):
    if len(values) == 1:
        return values[0], values[0], values[0]
    q1, median, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return median, q1, q3


def main(out, every):
    table, summary = [], []
    experiments = [e for e in ("a", "b") if os.path.isdir(os.path.join(out, e))]
    fig, axes = plt.subplots(1, len(experiments), figsize=(6.5 * len(experiments), 4.6),
                             squeeze=False)
    for ax, experiment in zip(axes[0], experiments):
        medians = {}
        for algorithm in sorted(os.listdir(os.path.join(out, experiment))):
            folder = os.path.join(out, experiment, algorithm)
            curves = [run_curve(os.path.join(folder, s), every) for s in sorted(os.listdir(folder))
                      if os.path.isfile(os.path.join(folder, s, "generations.csv"))]
            if not curves:
                continue
            points = []
            for i in range(min(len(c) for c in curves)):
                evaluations = curves[0][i][0]
                median, q1, q3 = quartiles([c[i][1] for c in curves])
                points.append((evaluations, median, q1, q3))
                table.append([experiment, algorithm, evaluations, len(curves), median, q1, q3])
            medians[algorithm] = points
            line, = ax.plot([p[0] for p in points], [p[1] for p in points], marker="o",
                            markersize=3, label="%s (%d seeds)" % (algorithm, len(curves)))
            ax.fill_between([p[0] for p in points], [p[2] for p in points],
                            [p[3] for p in points], color=line.get_color(), alpha=0.15)
        # the target: the GA's final median, and who reaches it with how many evaluations
        if "ga" in medians:
            target_evaluations, target = medians["ga"][-1][0], medians["ga"][-1][1]
            summary.append("%s: GA final median %.6g after %d evaluations" %
                           (experiment, target, target_evaluations))
            for algorithm, points in medians.items():
                reached = [p[0] for p in points if p[1] >= target]
                summary.append("  %s: %s" % (algorithm, "reaches it after %d evaluations (%.2f of "
                                             "the GA's)" % (reached[0], reached[0] / target_evaluations)
                                             if reached else "does not reach it"))
            ax.axhline(target, color="grey", linestyle="--", linewidth=0.8)
        ax.set_title(TITLES.get(experiment, experiment), fontsize=9)
        ax.set_xlabel("evaluations (trials) used")
        ax.set_ylabel("post-evaluated fitness of the best genome so far\n(median over seeds, "
                      "band: quartiles)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "benchmark.png"), dpi=120)
    with open(os.path.join(out, "benchmark.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["experiment", "algorithm", "evaluations", "seeds", "median", "q1", "q3"])
        writer.writerows(table)
    with open(os.path.join(out, "benchmark_summary.txt"), "w") as f:
        f.write("\n".join(summary) + "\n")
    print("\n".join(summary))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: optimizer_benchmark_plot.py OUT_DIR EVERY")
    main(sys.argv[1], int(sys.argv[2]))
