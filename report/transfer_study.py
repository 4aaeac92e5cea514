"""Issue 30.3's transfer study of one campaign whose run folders hold transfer cards
(scripts/transfer-study.sh writes them): which thesis orderings survive each target, how the
setups' ranking moves (Kendall's tau), and which controllers break.

  /usr/bin/python3 report/transfer_study.py CAMPAIGN_DIR OUT_DIR

writes into OUT_DIR (and prints as markdown):
  transfer_runs.csv       every card row of every run: setup, run, then the card's columns
  transfer_breaks.csv     per setup and target: runs, mean fitness over runs, mean and median
                          drop, and how many runs lose (p < 0.05 and A12 < 0.5) or gain
                          (p < 0.05 and A12 > 0.5) against their own evolved-in fidelity
  transfer_pairs.csv      every pair of setups (in campaign order) in every fidelity both
                          have, and over the realities where both evolved in one fidelity:
                          run means of each, run-level Mann-Whitney u, p and A12 of the second
                          against the first
  transfer_orderings.csv  transfer_tables.ordering_rows (run-level Mann-Whitney per target)
  transfer_tau.csv        transfer_tables.tau_rows
  transfer_study.png/.svg the drop of every setup in every target (mean +- sd over runs)
Exits 2 with the file and line on a campaign or card that cannot be read."""

import os
import statistics
import sys

import transfer_tables
from campaign_data import DataError, load_campaign
from checked_csv import InputProblem, read_checked_rows
from replication_tables import write_table
from report_stats import mann_whitney, mean_sd

SIGNIFICANT = transfer_tables.SIGNIFICANT


def run_card_rows(setup, run):
    """The card of one run as dicts (setup, run, then the card's columns, numbers as floats)."""
    path = os.path.join(run.dir, "transfer_card.csv")
    rows = []
    for line, row in read_checked_rows(path, transfer_tables.CARD_HEADER, "a transfer card"):
        try:
            numbers = {k: float(row[k]) for k in transfer_tables.CARD_HEADER[2:]}
        except ValueError:
            raise InputProblem("%s:%d: a column is not a number" % (path, line))
        rows.append({"setup": setup.name, "run": run.run, "target": row["target"],
                     "kind": row["kind"], **numbers})
    return rows


def break_rows(card_rows):
    """Per (setup, target) in first-seen order: runs, mean fitness, mean and median drop, and
    the runs that lose or gain significantly against their evolved-in fidelity."""
    groups = {}
    for row in card_rows:
        groups.setdefault((row["setup"], row["target"], row["kind"]), []).append(row)
    out = []
    for (setup, target, kind), rows in groups.items():
        drops = [r["drop"] for r in rows]
        out.append({"setup": setup, "target": target, "kind": kind, "runs": len(rows),
                    "mean": statistics.fmean(r["mean"] for r in rows),
                    "mean_drop": statistics.fmean(drops), "median_drop": statistics.median(drops),
                    "runs_losing": sum(r["p"] < SIGNIFICANT and r["a12"] < 0.5 for r in rows),
                    "runs_gaining": sum(r["p"] < SIGNIFICANT and r["a12"] > 0.5 for r in rows)})
    return out


def pair_rows(setups, cards):
    """Every pair of setups with cards (the earlier one first) in every target both have: a
    fidelity, or the mean over the realities when both evolved in the same fidelity (their
    realities are then the same draws)."""
    named = [s.name for s in setups if s.name in cards]
    rows = []
    for i, first in enumerate(named):
        for second in named[i + 1:]:
            a, b = cards[first], cards[second]
            same_home = len({c[transfer_tables.EVOLVED] for c in a + b}) == 1
            shared = [t for t in transfer_tables.targets_of(a) if t in transfer_tables.targets_of(b)]
            for target in shared:
                if target == transfer_tables.REALITIES and not same_home:
                    continue
                x, y = [c[target] for c in a], [c[target] for c in b]
                test = mann_whitney(y, x)
                rows.append({"first": first, "second": second, "target": target,
                             "runs_first": len(x), "runs_second": len(y),
                             "mean_first": mean_sd(x)[0], "mean_second": mean_sd(y)[0],
                             "u": test["u"], "p": test["p"], "a12": test["a12"]})
    return rows


def drops_by_setup(card_rows):
    """{setup: {target: [drop of each run]}}, setups and targets in first-seen order."""
    out = {}
    for row in card_rows:
        out.setdefault(row["setup"], {}).setdefault(row["target"], []).append(row["drop"])
    return out


def study_figure(card_rows, prefix):
    """PREFIX.png and .svg: per target (x), each setup's drop in percent, mean +- sd over its
    runs, in the setup's colour of every other figure (C0, C1, ... in campaign order)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from atomic_files import save_figure

    drops = drops_by_setup(card_rows)
    targets = list(dict.fromkeys(r["target"] for r in card_rows))
    fig, ax = plt.subplots(figsize=(max(6, 0.75 * len(targets) + 2), 3.8))
    width = 0.8 / max(1, len(drops))
    for k, (setup, by_target) in enumerate(drops.items()):
        xs = [i - 0.4 + width * (k + 0.5) for i, t in enumerate(targets) if t in by_target]
        stats = [mean_sd([100 * d for d in by_target[t]]) for t in targets if t in by_target]
        ax.errorbar(xs, [m for m, _ in stats], yerr=[sd for _, sd in stats], fmt="o", capsize=3,
                    color="C%d" % k, label="%s (%d runs)" % (setup, len(next(iter(by_target.values())))))
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_xticks(range(len(targets)))
    ax.set_xticklabels(targets, rotation=30, ha="right")
    ax.set_ylabel("drop against the evolved-in fidelity, %")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    paths = save_figure(fig, prefix)
    plt.close(fig)
    return paths


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    campaign_dir, out_dir = sys.argv[1], sys.argv[2]
    try:
        setups = load_campaign(campaign_dir)
        cards = [r for s in setups for run in s.runs for r in run_card_rows(s, run)]
        every = transfer_tables.setup_cards(setups)
    except (DataError, InputProblem) as e:
        print("transfer_study: %s" % e, file=sys.stderr)
        sys.exit(2)
    os.makedirs(out_dir, exist_ok=True)
    write_table(os.path.join(out_dir, "transfer_runs.csv"), cards)
    write_table(os.path.join(out_dir, "transfer_breaks.csv"), break_rows(cards))
    study_figure(cards, os.path.join(out_dir, "transfer_study"))
    pairs = pair_rows(setups, every)
    if pairs:
        write_table(os.path.join(out_dir, "transfer_pairs.csv"), pairs)
    orderings = transfer_tables.ordering_rows(setups, every)
    if orderings:
        write_table(os.path.join(out_dir, "transfer_orderings.csv"), orderings)
    taus = transfer_tables.tau_rows(setups, every)
    if taus:
        write_table(os.path.join(out_dir, "transfer_tau.csv"), taus)


if __name__ == "__main__":
    main()
