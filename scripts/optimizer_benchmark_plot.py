"""The optimizer benchmark's numbers and figure (scripts/optimizer-benchmark.sh).

    python3 scripts/optimizer_benchmark_plot.py OUT_DIR EVERY

Reads OUT_DIR/{a,b}/ALGORITHM/seedN/{generations.csv, post/gen_NNNNNN.csv}; writes
OUT_DIR/benchmark.csv (experiment, algorithm, evaluations, seeds, median, q1, q3 of the
post-evaluated fitness of the best genome so far), OUT_DIR/benchmark_summary.txt (per
experiment: the GA's final median, and per algorithm the fewest evaluations at which its median
reaches it) and OUT_DIR/benchmark.png (report/optimizer_benchmark_figure.py draws it; copied
into a campaign folder as optimizer_benchmark.csv, `swarmsense report` shows it too).
"""

import csv
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "report"))
import optimizer_benchmark_figure as figure  # noqa: E402
from atomic_files import write_atomically  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run_curve(run, every):
    """[(evaluations, post-evaluated mean fitness of the best genome so far)] of one run."""
    curve, best, best_at = [], None, None
    generations = read_csv(os.path.join(run, "generations.csv"))
    for row in generations:
        g = int(row["generation"])
        if best is None or float(row["best"]) > best:
            best, best_at = float(row["best"]), g
        if (g + 1) % every and g + 1 != len(generations):
            continue
        post = os.path.join(run, "post", "gen_%06d.csv" % best_at)
        fitness = [float(r["fitness"]) for r in read_csv(post)]
        curve.append((int(row["evaluations"]), statistics.fmean(fitness)))
    return curve


def quartiles(values):
    if len(values) == 1:
        return values[0], values[0], values[0]
    q1, median, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return median, q1, q3


def table(out, every):
    """benchmark.csv's rows: per experiment, algorithm and post-evaluation point."""
    rows = []
    for experiment in ("a", "b"):
        if not os.path.isdir(os.path.join(out, experiment)):
            continue
        for algorithm in sorted(os.listdir(os.path.join(out, experiment))):
            folder = os.path.join(out, experiment, algorithm)
            curves = [run_curve(os.path.join(folder, s), every) for s in sorted(os.listdir(folder))
                      if os.path.isfile(os.path.join(folder, s, "generations.csv"))]
            for i in range(min((len(c) for c in curves), default=0)):
                median, q1, q3 = quartiles([c[i][1] for c in curves])
                rows.append({"experiment": experiment, "algorithm": algorithm,
                             "evaluations": curves[0][i][0], "seeds": len(curves),
                             "median": median, "q1": q1, "q3": q3})
    return rows


def main(out, every):
    rows = table(out, every)
    figure.write_rows(os.path.join(out, "benchmark.csv"), rows)
    figure.draw(rows, out, "benchmark", formats=("png",))
    lines = figure.summary(rows)
    write_atomically(os.path.join(out, "benchmark_summary.txt"), "\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: optimizer_benchmark_plot.py OUT_DIR EVERY")
    main(sys.argv[1], int(sys.argv[2]))
