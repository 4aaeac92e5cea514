"""The report's tables, as lists of dicts (one per row); written as CSV, markdown and HTML."""

import itertools
import os

from report_stats import mann_whitney, mean_sd
import scenario_table
from thesis_values import (thesis_claim, thesis_other_config_result, thesis_result,
                           thesis_scale, thesis_trial_seconds)

# at most this many setups are compared pairwise; beyond it, only the thesis' setups and the
# best setup of each variant
MAX_ALL_PAIRS = 6


def _task_means(setup):
    """Per run: mean of the scenario's task term (preys, foraged) over post-evaluation."""
    term = scenario_table.task_term(setup.scenario)
    if not term:
        return []
    return [mean_sd(row[term] for row in run.evaluation())[0] for run in setup.runs]


def task_factor(setup, run):
    """The plain factor that rescales a run's task counts to the thesis' trial length: thesis
    trial seconds / ours (= thesis steps / our steps at the same 0.1 s control step); None when
    the thesis has no such scenario or the run's trial length is not recorded."""
    thesis_s, ours_s = thesis_trial_seconds(setup.scenario), run.trial_seconds()
    if thesis_s is None or not ours_s:
        return None
    return thesis_s / ours_s


def common(values):
    """The one value all runs share, or "a/b" (text) when they differ, "" when none is known."""
    known = sorted({v for v in values if v is not None})
    if not known:
        return ""
    if len(known) == 1:
        return known[0]
    return "/".join("%g" % v for v in known)


def _whole(value):
    """A count read as float (40.0) as an int (40); anything else as it is."""
    return int(value) if isinstance(value, float) and value.is_integer() else value


def _rescaled_task(setup, term):
    """(runs mean, runs sd, best mean, best sd, factor) of the task counts rescaled to the
    thesis' trial length, each run by its own factor; "" where a factor is unknown."""
    factors = [task_factor(setup, run) for run in setup.runs]
    if not term or any(f is None for f in factors):
        return "", "", "", "", ""
    per_run = [f * mean_sd(r[term] for r in run.evaluation())[0]
               for run, f in zip(setup.runs, factors)]
    best = setup.best()
    best_factor = task_factor(setup, best)
    best_values = [best_factor * r[term] for r in best.evaluation()]
    return mean_sd(per_run) + mean_sd(best_values) + (common(factors),)


def scale_table(setups):
    """The campaign's scale beside the thesis' for each setup's experiment, and the compute
    time: evolution wall seconds summed over the runs (runs.csv `seconds`) and the sum of each
    run's generations.csv `seconds` column."""
    rows = []
    for s in setups:
        thesis = thesis_scale(s.scenario) or {}

        def ours(key):
            return _whole(common(run.setting(key) for run in s.runs))

        steps = ours("trial.steps")
        trial = common(run.trial_seconds() for run in s.runs)
        sources = sorted({os.path.basename(run.settings_path) for run in s.runs
                          if run.settings is not None})
        rows.append({
            "setup": s.name, "scenario": s.scenario, "experiment": thesis.get("experiment", ""),
            "population": ours("evolution.population"),
            "thesis_population": thesis.get("population", ""),
            "generations": _whole(common(float(run.evolved) for run in s.runs)),
            "thesis_generations": thesis.get("generations", ""),
            "samples": ours("evolution.samples"), "thesis_samples": thesis.get("samples", ""),
            "steps": steps, "thesis_steps": thesis.get("steps", ""),
            "trial_s": _whole(round(trial, 9)) if isinstance(trial, float) else trial,
            "thesis_trial_s": _whole(thesis_trial_seconds(s.scenario) or ""),
            "runs": len(s.runs), "thesis_runs": thesis.get("runs", ""),
            "post_samples": _whole(common(float(run.samples) for run in s.runs)),
            "thesis_post_samples": thesis.get("post_samples", ""),
            "task_factor": common(task_factor(s, run) for run in s.runs),
            "evolution_seconds": sum(run.seconds for run in s.runs),
            "generations_seconds": sum(sum(g["seconds"] for g in run.generations())
                                       for run in s.runs),
            "settings_from": "/".join(sources) or "not recorded",
        })
    return rows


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
        task_term = scenario_table.task_term(s.scenario)
        best_rows = best.evaluation()
        task_mean, task_sd = mean_sd(_task_means(s)) if task_term else ("", "")
        best_task = mean_sd(r[task_term] for r in best_rows) if task_term else ("", "")
        rescaled = _rescaled_task(s, task_term)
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
            "task_factor": rescaled[4],
            "task_runs_rescaled_mean": rescaled[0], "task_runs_rescaled_sd": rescaled[1],
            "task_best_rescaled_mean": rescaled[2], "task_best_rescaled_sd": rescaled[3],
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
    compares its 30 runs), and over the post-evaluation samples of the two best runs, which
    compare two controllers, not two setups, and so carry no thesis claim (issue 28)."""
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
                # two best runs' samples compare two controllers, not two setups: no claim
                "thesis": thesis_claim(a, b) if level == "runs" else "",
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
        factor = task_factor(s, s.best())
        for (robots, preys), consumed in sorted(groups.items()):
            mean, sd = mean_sd(consumed)
            rescaled = mean_sd(factor * c for c in consumed) if factor is not None else ("", "")
            rows.append({"setup": s.name, "robots": robots, "preys": preys,
                         "samples": len(consumed), "consumed_mean": mean, "consumed_sd": sd,
                         "task_factor": factor if factor is not None else "",
                         "consumed_rescaled_mean": rescaled[0],
                         "consumed_rescaled_sd": rescaled[1]})
    return rows


def _largest_combination(rows):
    """Predator-prey: ("RxP", rows) of the combination with the most robots, then preys."""
    if not rows or "robots" not in rows[0] or "preys_present" not in rows[0]:
        return "", []
    key = max((r["robots"], r["preys_present"]) for r in rows)
    return "%dx%d" % (int(key[0]), int(key[1])), [
        r for r in rows if (r["robots"], r["preys_present"]) == key]


def other_evaluation_table(setups):
    """Best genomes post-evaluated in other configs (evaluation_<stem>.csv: the thesis' trial
    length, the scaled arena, faults), beside the thesis' value where it reports one: task
    counts rescaled to the thesis' trial length by the evaluation's own trial_steps."""
    rows = []
    for s in setups:
        term = scenario_table.task_term(s.scenario)
        thesis_steps = (thesis_scale(s.scenario) or {}).get("steps")
        for run in s.runs:
            for e in run.other_evaluations():
                fitness = mean_sd(r["fitness"] for r in e.rows)
                task = mean_sd(r[term] for r in e.rows) if term else ("", "")
                factor = thesis_steps / e.trial_steps if thesis_steps and e.trial_steps else ""
                combination, largest = _largest_combination(e.rows)
                thesis = thesis_other_config_result(s, e.stem) or {}
                thesis_task = _pm(thesis.get("task"))
                rows.append({
                    "setup": s.name, "run": run.run, "best_run": int(run.run == s.best_run),
                    "file": e.name, "config": e.config,
                    "trial_steps": _whole(e.trial_steps) if e.trial_steps else "",
                    "samples": len(e.rows), "mean": fitness[0], "sd": fitness[1],
                    "task": term, "task_mean": task[0], "task_sd": task[1],
                    "task_factor": factor,
                    "task_rescaled_mean": factor * task[0] if factor != "" and term else "",
                    "largest_combination": combination,
                    "largest_task_mean": mean_sd(r[term] for r in largest)[0] if largest else "",
                    "thesis_mean": _pm(thesis.get("fitness"))[0],
                    "thesis_task_mean": thesis_task[0],
                    "thesis_task_sd": "" if thesis_task[1] is None else thesis_task[1],
                    "thesis_source": thesis.get("source", "")})
    return rows
