"""The report's tables, as lists of dicts (one per row); written as CSV, markdown and HTML."""

import itertools

from report_stats import mann_whitney, mean_sd
from thesis_values import TASK_TERM, thesis_claim, thesis_result

# at most this many setups are compared pairwise; beyond it, only the thesis' setups and the
# best setup of each variant
MAX_ALL_PAIRS = 6


def _task_means(setup):
    """Per run: mean of the scenario's task term (preys, foraged) over post-evaluation."""
    term = TASK_TERM.get(setup.scenario)
    if not term:
        return []
    return [mean_sd(row[term] for row in run.evaluation())[0] for run in setup.runs]


def _pm(pair):
    return (pair[0], pair[1]) if pair else ("", "")


def performance_table(setups):
    """Thesis Tables 3.x, 4.1, 4.2: mean +- sd of the post-evaluated best genomes per setup.

    `runs_*`: over the runs, of each run's post-evaluated mean; `best_*`: over the
    post-evaluation samples of the setup's best run; `thesis_*`: the thesis' mean +- sd.
    """
    rows = []
    for s in setups:
        runs_mean, runs_sd = mean_sd(s.run_means())
        best = s.best()
        task_term = TASK_TERM.get(s.scenario, "")
        best_rows = best.evaluation()
        task_mean, task_sd = mean_sd(_task_means(s)) if task_term else ("", "")
        best_task = mean_sd(r[task_term] for r in best_rows) if task_term else ("", "")
        thesis = thesis_result(s) or {}
        thesis_fitness, thesis_task = _pm(thesis.get("fitness")), _pm(thesis.get("task"))
        rows.append({
            "setup": s.name, "scenario": s.scenario, "variant": s.variant, "hidden": s.hidden,
            "genes": s.genes, "runs": len(s.runs),
            "runs_mean": runs_mean, "runs_sd": runs_sd,
            "best_run": best.run, "best_samples": best.samples,
            "best_mean": best.mean, "best_sd": best.sd,
            "task": task_term, "task_runs_mean": task_mean, "task_runs_sd": task_sd,
            "task_best_mean": best_task[0], "task_best_sd": best_task[1],
            "thesis_mean": thesis_fitness[0], "thesis_sd": thesis_fitness[1],
            "thesis_task_mean": thesis_task[0], "thesis_task_sd": thesis_task[1],
            "thesis_source": thesis.get("source", ""),
        })
    return rows


def compared_pairs(setups):
    """Pairs of setups (same scenario) to test: all of them for a few setups, else those with
    thesis values and the best setup (highest mean over runs) of each variant."""
    chosen = setups
    if len(setups) > MAX_ALL_PAIRS:
        best_of_variant = {}
        for s in setups:
            key = (s.scenario, s.variant)
            if key not in best_of_variant or mean_sd(s.run_means())[0] > mean_sd(
                    best_of_variant[key].run_means())[0]:
                best_of_variant[key] = s
        keep = {s.name for s in setups if thesis_result(s)} | {s.name for s in best_of_variant.values()}
        chosen = [s for s in setups if s.name in keep]
    return [(a, b) for a, b in itertools.combinations(chosen, 2) if a.scenario == b.scenario]


def mann_whitney_table(setups):
    """Mann-Whitney U tests between setups: over the runs' post-evaluated means (as the thesis
    compares its 30 runs), and over the post-evaluation samples of the two best runs."""
    rows = []
    for a, b in compared_pairs(setups):
        levels = [("runs", a.run_means(), b.run_means()),
                  ("best_samples", [r["fitness"] for r in a.best().evaluation()],
                   [r["fitness"] for r in b.best().evaluation()])]
        for level, x, y in levels:
            test = mann_whitney(x, y)
            rows.append({
                "setup_a": a.name, "setup_b": b.name, "level": level,
                "n_a": test["n1"], "n_b": test["n2"],
                "mean_a": mean_sd(x)[0], "mean_b": mean_sd(y)[0],
                "u": test["u"], "p": test["p"], "a12": test["a12"], "r": test["r"],
                "thesis": thesis_claim(a, b),
            })
    return rows


def condition_table(setups):
    """Thesis Figure 4.5 as numbers: preys consumed per (robots, preys) combination by each
    predator-prey setup's best run."""
    rows = []
    for s in setups:
        if s.scenario != "predator_prey":
            continue
        groups = {}
        for r in s.best().evaluation():
            groups.setdefault((int(r["robots"]), int(r["preys_present"])), []).append(r["preys"])
        for (robots, preys), consumed in sorted(groups.items()):
            mean, sd = mean_sd(consumed)
            rows.append({"setup": s.name, "robots": robots, "preys": preys,
                         "samples": len(consumed), "consumed_mean": mean, "consumed_sd": sd})
    return rows
