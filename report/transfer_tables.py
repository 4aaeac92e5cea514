"""The campaign report's transfer section (issue 30): when the runs have transfer cards
(`swarmsense transfer-card RUN_DIR` writes RUN_DIR/transfer_card.csv), whether each thesis
ordering still holds in every fidelity and over the pseudo-realities, and Kendall's tau between
the setups' ranking in the evolved-in fidelity and in each other target.

A run's value in a target is its card's mean fitness there; "pseudo_realities" is the mean of
the card's pseudo-reality means. An ordering "better > worse" holds in a target when the better
setup's run values have the larger mean and a two-sided Mann-Whitney p < 0.05 over the runs
(report_stats.mann_whitney, as the campaign's own table). Kendall's tau (scipy's tau-b) ranks
every setup of a task with cards by its mean over runs. Pure functions of the setups."""

import csv
import os

from campaign_data import DataError
from report_stats import mann_whitney, mean_sd
from thesis_values import CLAIMS, is_thesis_setup

CARD_HEADER = ["target", "kind", "mean", "sd", "drop", "a12", "a12_low", "a12_high", "p"]
EVOLVED = "evolved_in"  # key of the evolved-in fidelity's name in a card
REALITIES = "pseudo_realities"
SIGNIFICANT = 0.05

ORDERING_COLUMNS = ["ordering", "target", "n_better", "n_worse", "mean_better", "mean_worse",
                    "u", "p", "a12", "holds"]
TAU_COLUMNS = ["scenario", "target", "setups", "tau", "p"]


def read_card(run_dir):
    """{target: mean} of RUN_DIR/transfer_card.csv: every fidelity, REALITIES for the mean over
    its pseudo-realities, and EVOLVED naming the evolved-in fidelity (its first row); None
    without a card."""
    path = os.path.join(run_dir, "transfer_card.csv")
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows or rows[0] != CARD_HEADER or len(rows) < 2:
        raise DataError("%s: not a transfer card (header %s and a baseline row)" % (path, ",".join(CARD_HEADER)))
    card, realities = {}, []
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(CARD_HEADER):
            raise DataError("%s:%d: %d columns, expected %d" % (path, line, len(row), len(CARD_HEADER)))
        try:
            mean = float(row[2])
        except ValueError:
            raise DataError("%s:%d: mean '%s' is not a number" % (path, line, row[2][:40]))
        if line == 2:
            card[EVOLVED] = row[0]
        if row[1] == "fidelity":
            card[row[0]] = mean
        else:
            realities.append(mean)
    if realities:
        card[REALITIES] = sum(realities) / len(realities)
    return card


def setup_cards(setups):
    """{setup name: [card of each run]} for the setups whose every run has a card."""
    cards = {}
    for s in setups:
        runs = [read_card(run.dir) for run in s.runs]
        if runs and all(c is not None for c in runs):
            cards[s.name] = runs
    return cards


def targets_of(runs):
    """The targets every run's card has: the evolved-in fidelity first, then the other
    fidelities by name, the realities last."""
    common = set(runs[0]) - {EVOLVED}
    for card in runs[1:]:
        common &= set(card)
    evolved = runs[0][EVOLVED]
    middle = sorted(t for t in common if t not in (evolved, REALITIES))
    return [t for t in [evolved] + middle + [REALITIES] if t in common]


def ordering_rows(setups, cards=None):
    """One row per thesis ordering (thesis_values.CLAIMS) between two thesis setups with cards
    (the campaign's first setup of each variant), per target both have."""
    cards = setup_cards(setups) if cards is None else cards
    by_variant = {}
    for s in setups:
        if s.name in cards and is_thesis_setup(s):
            by_variant.setdefault((s.scenario, s.variant), s)
    rows = []
    for (scenario, better, worse) in CLAIMS:
        a, b = by_variant.get((scenario, better)), by_variant.get((scenario, worse))
        if a is None or b is None:
            continue
        shared = [t for t in targets_of(cards[a.name]) if t in targets_of(cards[b.name])]
        for target in shared:
            x = [card[target] for card in cards[a.name]]
            y = [card[target] for card in cards[b.name]]
            test = mann_whitney(x, y)
            rows.append({"ordering": "%s > %s" % (a.name, b.name), "target": target,
                         "n_better": len(x), "n_worse": len(y), "mean_better": mean_sd(x)[0],
                         "mean_worse": mean_sd(y)[0], "u": test["u"], "p": test["p"],
                         "a12": test["a12"],
                         "holds": "yes" if mean_sd(x)[0] > mean_sd(y)[0] and test["p"] < SIGNIFICANT else "no"})
    return rows


def tau_rows(setups, cards=None):
    """Per task with at least two setups with cards (evolved in one fidelity), per target
    besides the evolved-in one: Kendall's tau-b between the setups' mean over runs there and
    in the evolved-in fidelity."""
    from scipy import stats

    cards = setup_cards(setups) if cards is None else cards
    rows = []
    for scenario in dict.fromkeys(s.scenario for s in setups):
        names = [s.name for s in setups if s.scenario == scenario and s.name in cards]
        if len(names) < 2:
            continue
        every = [c for n in names for c in cards[n]]
        if len({c[EVOLVED] for c in every}) != 1:
            continue  # setups evolved in different fidelities have no common baseline
        home = every[0][EVOLVED]
        evolved = [mean_sd([c[home] for c in cards[n]])[0] for n in names]
        for target in targets_of(every)[1:]:
            there = [mean_sd([c[target] for c in cards[n]])[0] for n in names]
            result = stats.kendalltau(evolved, there)
            rows.append({"scenario": scenario, "target": target, "setups": len(names),
                         "tau": float(result[0]), "p": float(result[1])})
    return rows

