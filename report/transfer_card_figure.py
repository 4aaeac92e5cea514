#!/usr/bin/python3
"""The transfer-card figure: one row per target of a transfer_card.csv (`swarmsense
transfer-card` writes it: target,kind,mean,sd,drop,a12,a12_low,a12_high,p), the evolved-in
fidelity (the baseline) on top, then the other fidelities, then the pseudo-realities. Left: the
fitness, mean +- sd, against the baseline's mean (dashed), with the drop in percent. Right: A12
against the baseline with its 95 % bootstrap interval (0.5: no difference; below: worse); a
filled marker is a target whose fitness differs from the baseline's (Mann-Whitney p < 0.05).

    /usr/bin/python3 report/transfer_card_figure.py CSV --out PREFIX

writes PREFIX.png and PREFIX.svg (no dates inside: re-runs give the same files). Exit 2 with a
one-line message on a bad input.
"""

import sys

sys.dont_write_bytecode = True  # nothing written into the source folder

import math  # noqa: E402
import os  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from atomic_files import save_figure  # noqa: E402
from checked_csv import InputProblem, read_checked_rows  # noqa: E402
from palette import hex as colour  # noqa: E402

COLUMNS = ["target", "kind", "mean", "sd", "drop", "a12", "a12_low", "a12_high", "p"]
KINDS = ("fidelity", "pseudo_reality")
NUMBERS = COLUMNS[2:]
SIGNIFICANT = 0.05


def read_card(path):
    """The rows of a transfer_card.csv, each a dict with numbers as floats; the first the baseline."""
    card = []
    for line, values in read_checked_rows(path, COLUMNS, "a transfer card"):
        if values["kind"] not in KINDS:
            raise InputProblem("%s:%d: kind must be fidelity or pseudo_reality, got %r" % (path, line, values["kind"]))
        try:
            values.update({k: float(values[k]) for k in NUMBERS})
        except ValueError:
            raise InputProblem("%s:%d: %s must be numbers" % (path, line, ", ".join(NUMBERS)))
        card.append(values)
    if not card or card[0]["kind"] != "fidelity":
        raise InputProblem("%s: the first row must be the evolved-in fidelity" % path)
    return card


def row_colour(row, index):
    """The baseline in ink, other fidelities in the sensors' blue, realities in the robots' orange."""
    if index == 0:
        return colour("ink")
    return colour("target_sector") if row["kind"] == "fidelity" else colour("robot")


def draw(card, title, out_prefix):
    """Both panels of the card; saves PREFIX.png and PREFIX.svg."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(card)
    ys = list(range(n))[::-1]  # the baseline on top
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 1.2 + 0.32 * n), sharey=True,
                                      gridspec_kw={"width_ratios": [3, 2]})
    base = card[0]["mean"]
    for i, (row, y) in enumerate(zip(card, ys)):
        c = row_colour(row, i)
        filled = i == 0 or row["p"] < SIGNIFICANT
        face = c if filled else "none"
        # fitness, mean +- sd, and the drop
        left.errorbar(row["mean"], y, xerr=row["sd"], fmt="o", color=c, markerfacecolor=face, capsize=3)
        if i > 0 and not math.isnan(row["drop"]):
            left.annotate("%+.0f %%" % (-100 * row["drop"]), (row["mean"], y), xytext=(6, 5),
                          textcoords="offset points", fontsize=7, color=c)
        # A12 and its interval
        right.errorbar(row["a12"], y, xerr=[[row["a12"] - row["a12_low"]], [row["a12_high"] - row["a12"]]],
                       fmt="o", color=c, markerfacecolor=face, capsize=3)
    left.axvline(base, color=colour("ink"), linestyle="--", linewidth=0.8)
    right.axvline(0.5, color=colour("ink"), linestyle="--", linewidth=0.8)
    left.set_yticks(ys)
    left.set_yticklabels(["%s (evolved in)" % card[0]["target"]] + [r["target"] for r in card[1:]], fontsize=8)
    left.set_xlabel("fitness (mean +- sd; dashed: evolved-in mean; text: change)", fontsize=8)
    right.set_xlabel("A12 vs evolved-in, 95 % bootstrap interval", fontsize=8)
    right.set_xlim(0, 1)
    for ax in (left, right):
        ax.grid(alpha=0.3, axis="x")
        ax.tick_params(labelsize=8)
    fig.suptitle("%s  (blue: fidelities, orange: pseudo-realities; filled: p < %.2g)" % (title, SIGNIFICANT),
                 fontsize=9)
    written = save_figure(fig, out_prefix)
    plt.close(fig)
    return written


def parse_args(argv):
    """(csv path, out prefix) from the command line."""
    if len(argv) != 3 or argv[1] != "--out" or argv[0].startswith("--"):
        raise InputProblem("usage: transfer_card_figure.py CSV --out PREFIX")
    return argv[0], argv[2]


def main(argv):
    try:
        path, out = parse_args(argv)
        card = read_card(path)
    except InputProblem as e:
        print("transfer_card_figure: %s" % e, file=sys.stderr)
        return 2
    title = "Transfer card of %s" % os.path.basename(os.path.dirname(os.path.abspath(path)))
    draw(card, title, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
