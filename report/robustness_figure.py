#!/usr/bin/python3
"""The robustness figure: fitness (mean +- sd over the post-evaluation samples) against the level
of one fault, one line per robustness CSV (`swarmsense robustness` writes them:
key,level,samples,failed,mean,sd,median,drop_percent,u,p,effect). A filled marker is a level
whose fitness differs from the first level's (Mann-Whitney p < 0.05), a hollow one is not.

    /usr/bin/python3 report/robustness_figure.py CSV [CSV...] [--label NAME]... --out PREFIX

writes PREFIX.png and PREFIX.svg (no dates inside: re-runs give the same files). Several CSVs
(e.g. the collective and the onboard setup of experiment B under the same sweep) share one
figure; every CSV must sweep the same key. --label names the lines in CSV order (default: the
folder each CSV is in). Exit 2 with a one-line message on a bad input.
"""

import sys

sys.dont_write_bytecode = True  # nothing written into the source folder

import os  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_files import save_figure  # noqa: E402
from checked_csv import InputProblem, read_checked_rows  # noqa: E402

COLUMNS = ["key", "level", "samples", "failed", "mean", "sd", "median", "drop_percent", "u", "p",
           "effect"]
MARKERS = "osD^vP*Xph<>"
SIGNIFICANT = 0.05


def read_sweep(path):
    """The rows of one robustness CSV: (key, [(level text, mean, sd, p), ...])."""
    points, keys = [], set()
    for line, values in read_checked_rows(path, COLUMNS, "a robustness CSV"):
        try:
            points.append((values["level"], float(values["mean"]), float(values["sd"]), float(values["p"])))
        except ValueError:
            raise InputProblem("%s:%d: mean, sd and p must be numbers" % (path, line))
        keys.add(values["key"])
    if len(keys) != 1 or len(points) < 2:
        raise InputProblem("%s: needs one key and at least two levels" % path)
    return keys.pop(), points


def numeric_levels(sweeps):
    """The levels as numbers when every one is a number, else None (categorical axis)."""
    try:
        return [[float(level) for level, _, _, _ in points] for _, points in sweeps]
    except ValueError:
        return None


def draw(sweeps, labels, out_prefix):
    """Plots every sweep on one axis and saves PREFIX.png and PREFIX.svg."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    key = sweeps[0][0]
    xs = numeric_levels(sweeps)
    categories = [] if xs else list(dict.fromkeys(lv for _, pts in sweeps for lv, _, _, _ in pts))
    fig, ax = plt.subplots(figsize=(6, 4))
    for k, ((_, points), label) in enumerate(zip(sweeps, labels)):
        x = xs[k] if xs else [categories.index(level) for level, _, _, _ in points]
        means = [m for _, m, _, _ in points]
        sds = [s for _, _, s, _ in points]
        marker = MARKERS[k % len(MARKERS)]
        line = ax.errorbar(x, means, yerr=sds, marker=marker, capsize=3, label=label,
                           markerfacecolor="none")
        colour = line[0].get_color()
        # filled: differs from the first level (p < 0.05)
        sig = [(xi, m) for xi, m, (_, _, _, p) in zip(x, means, points) if p < SIGNIFICANT]
        if sig:
            ax.plot([a for a, _ in sig], [b for _, b in sig], marker, color=colour, linestyle="none")
    if not xs:
        ax.set_xticks(range(len(categories)))
        ax.set_xticklabels(categories)
    ax.set_xlabel("faults." + key)
    ax.set_ylabel("fitness (mean +- sd)")
    ax.set_title("Robustness to faults.%s (filled: p < %.2g vs the first level)" % (key, SIGNIFICANT),
                 fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    written = save_figure(fig, out_prefix)
    plt.close(fig)
    return written


def parse_args(argv):
    """(csv paths, labels, out prefix) from the command line."""
    csvs, labels, out = [], [], None
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("--label", "--out"):
            if i + 1 >= len(argv):
                raise InputProblem("%s needs a value" % a)
            (labels.append(argv[i + 1]) if a == "--label" else None)
            out = argv[i + 1] if a == "--out" else out
            i += 2
        elif a.startswith("--"):
            raise InputProblem("unknown flag %s (allowed: --label, --out)" % a)
        else:
            csvs.append(a)
            i += 1
    if not csvs or not out:
        raise InputProblem("usage: robustness_figure.py CSV [CSV...] [--label NAME]... --out PREFIX")
    if labels and len(labels) != len(csvs):
        raise InputProblem("%d labels for %d CSVs: give one --label per CSV, or none" % (len(labels), len(csvs)))
    labels = labels or [os.path.basename(os.path.dirname(os.path.abspath(c))) for c in csvs]
    return csvs, labels, out


def main(argv):
    try:
        csvs, labels, out = parse_args(argv)
        sweeps = [read_sweep(c) for c in csvs]
        if len({key for key, _ in sweeps}) != 1:
            raise InputProblem("the CSVs sweep different keys (%s): one figure is one key" %
                               ", ".join(sorted({key for key, _ in sweeps})))
    except InputProblem as e:
        print("robustness_figure: %s" % e, file=sys.stderr)
        return 2
    for path in draw(sweeps, labels, out):
        print("wrote %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
