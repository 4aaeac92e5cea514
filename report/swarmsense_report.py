#!/usr/bin/python3
"""swarmsense report: the tables, statistics, figures and HTML page of a finished campaign.

    /usr/bin/python3 report/swarmsense_report.py CAMPAIGN_DIR [--out DIR]

Reads only the documented outputs (setups.csv, runs.csv, each run's evaluation.csv and
generations.csv, each setup's best_trace.csv; see report/README.md) and writes DIR (default
CAMPAIGN_DIR/report): performance, mann_whitney, sensor_range and conditions tables as .csv
and .md, figures/*.png and *.svg (with the gap per generation of dynamic setups, replayed and
cached by gap_per_generation.py), and index.html. A single run's folder (generations.csv, no
setups.csv) gets run_report.py's report instead. Everything is written into a temporary
folder beside DIR and renamed over it at the end, so DIR is never half-written. Exit code 2 on
bad input (a missing or damaged file, named with its line), 1 on anything else (one line; the
traceback goes to a log file it names).
"""

import sys

sys.dont_write_bytecode = True  # nothing written into the source folder

import argparse  # noqa: E402
import csv  # noqa: E402
import io  # noqa: E402
import os  # noqa: E402
import shutil  # noqa: E402
import signal  # noqa: E402
import tempfile  # noqa: E402
import traceback  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from atomic_files import write_atomically  # noqa: E402
from campaign_data import (TRACE_HEADER, DataError, load_campaign, read_numeric_csv,  # noqa: E402
                           read_threads)
from report_format import display_columns  # noqa: E402
import gap_per_generation  # noqa: E402

# matplotlib and scipy take a second or two to import: not before the data has been read
report_figures = report_html = report_tables = transfer_tables = mean_sd = None


def import_builders():
    """The modules that build tables and figures (matplotlib, scipy)."""
    global report_figures, report_html, report_tables, transfer_tables, mean_sd
    import report_figures
    import report_html
    import report_tables
    import transfer_tables
    from report_stats import mean_sd


def format_cell(value):
    """A table cell for CSV: floats in their shortest exact form."""
    return repr(value) if isinstance(value, float) else str(value)


def table_csv(rows, columns):
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([format_cell(row[c]) for c in columns])
    return out.getvalue()


def table_markdown(title, rows, columns, labels=None):
    shown = display_columns(columns, labels)
    lines = ["## " + title, "", "| " + " | ".join(label for label, _ in shown) + " |",
             "|" + "---|" * len(shown)]
    for row in rows:
        lines.append("| " + " | ".join(cell(row) for _, cell in shown) + " |")
    return "\n".join(lines) + "\n"


def sensor_range_rows(setups):
    """Figure 3.4's numbers: for each foraging setup, the range - distance gap of its best run's
    trace over the figure's window and over the whole trial."""
    rows = []
    for s in setups:
        if s.scenario != "foraging" or not s.trace or not os.path.exists(s.trace):
            continue
        trace = read_numeric_csv(s.trace, TRACE_HEADER)
        window, gap = report_figures.sensor_window(trace)
        whole = mean_sd(r["range"] - r["closest_prey"] for r in trace)[0]
        rows.append({"setup": s.name, "variant": s.variant, "window_start_s": window[0]["time"],
                     "window_end_s": window[-1]["time"], "gap_window_m": gap,
                     "gap_trial_m": whole,
                     # the thesis reports the gap of its dynamic sensors only
                     "thesis_gap_m": report_figures.RANGE_GAP_M if s.variant == "dynamic" else "",
                     "_trace": trace, "_setup": s})
    return rows


# columns of each table, in order
TABLES = {
    "scale": ["setup", "scenario", "experiment", "population", "thesis_population", "generations",
              "thesis_generations", "samples", "thesis_samples", "steps", "thesis_steps",
              "trial_s", "thesis_trial_s", "runs", "thesis_runs", "post_samples",
              "thesis_post_samples", "task_factor", "evolution_seconds", "generations_seconds",
              "settings_from"],
    "performance": ["setup", "scenario", "variant", "hidden", "genes", "runs", "runs_mean",
                    "runs_sd", "best_run", "best_samples", "best_mean", "best_sd", "task",
                    "task_runs_mean", "task_runs_sd", "task_best_mean", "task_best_sd",
                    "task_factor", "task_runs_rescaled_mean", "task_runs_rescaled_sd",
                    "task_best_rescaled_mean", "task_best_rescaled_sd",
                    "thesis_mean", "thesis_sd", "thesis_task_mean", "thesis_task_sd",
                    "thesis_source"],
    "mann_whitney": ["setup_a", "setup_b", "level", "n_a", "n_b", "mean_a", "mean_b", "u", "p",
                     "a12", "r", "thesis"],
    "sensor_range": ["setup", "variant", "window_start_s", "window_end_s", "gap_window_m",
                     "gap_trial_m", "thesis_gap_m"],
    "conditions": ["setup", "robots", "preys", "samples", "consumed_mean", "consumed_sd",
                   "task_factor", "consumed_rescaled_mean", "consumed_rescaled_sd"],
    "other_evaluations": ["setup", "run", "best_run", "file", "config", "trial_steps", "samples",
                          "mean", "sd", "task", "task_mean", "task_sd", "task_factor",
                          "task_rescaled_mean", "largest_combination", "largest_task_mean",
                          "thesis_mean", "thesis_task_mean", "thesis_task_sd", "thesis_source"],
    "transfer_orderings": ["ordering", "target", "n_better", "n_worse", "mean_better",
                           "mean_worse", "u", "p", "a12", "holds"],
    "transfer_tau": ["scenario", "target", "setups", "tau", "p"],
}

TITLES = {
    "scale": "Scale of this campaign beside the thesis' (ours / thesis)",
    "performance": "Post-evaluated fitness of the best genomes per setup (thesis Tables 3.x, 4.1, 4.2)",
    "mann_whitney": "Mann-Whitney U tests between setups (two-sided)",
    "sensor_range": "Sensor range minus distance to the closest prey (thesis Figure 3.4: 0.112 m, dynamic sensors)",
    "conditions": "Preys consumed per (robots, preys) combination (thesis Figure 4.5)",
    "other_evaluations": "Best genomes post-evaluated in other configs (`evaluate --config`, "
                         "`--faults`): the thesis' trial length, the scalability test",
    "transfer_orderings": "Thesis orderings in every fidelity and over the pseudo-realities "
                          "(transfer cards)",
    "transfer_tau": "Kendall's tau between the setups' ranking in the evolved-in fidelity and "
                    "in each other (transfer cards)",
}

RESCALE_NOTE = ("our counts x task_factor = the thesis' trial length / ours "
                "(thesis steps / our steps at 0.1 s per step), a plain factor that assumes "
                "counts grow in proportion to the trial's length; fitness is never rescaled.")

NOTES = {
    "scale": "population: genomes per generation; generations: evolved (runs.csv); samples: "
             "trials per genome per generation; steps and trial_s: trial length (0.1 s control "
             "steps); runs: evolutionary runs per setup; post_samples: post-evaluation samples "
             "of each run's best genome; task_factor: thesis trial length / ours, the factor "
             "of the rescaled task counts; evolution_seconds: sum over the setup's runs of "
             "runs.csv seconds (evolution wall time); generations_seconds: sum of every "
             "generations.csv seconds; settings_from: the file the scale was read from (each "
             "run's config.yaml, else the campaign.yaml's overrides).",
    "performance": "runs: over the runs, of each run's best genome's mean over its post-evaluation "
                   "samples; best: over the best run's post-evaluation samples; task: preys "
                   "consumed (experiments A, B) or units foraged (C), as counted in our trials; "
                   "task_*_rescaled: " + RESCALE_NOTE + " thesis: the "
                   "thesis' mean ± sd (thesis_source).",
    "mann_whitney": "level runs: the runs' post-evaluated means (n = runs per setup); "
                    "best_samples: the two best runs' post-evaluation samples, two controllers "
                    "rather than two setups (each best run was picked on these very samples), so "
                    "never a thesis claim. u: U of setup_a "
                    "(ties count 1/2); p: two-sided (scipy.stats.mannwhitneyu); a12: "
                    "Vargha-Delaney A12 = u / (n_a n_b), the chance that setup_a beats setup_b; "
                    "r: rank-biserial correlation 2 A12 - 1.",
    "sensor_range": "gap: sensor range minus distance to the closest prey, mean over the best "
                    "run's post-evaluation sample 0, over the figure's window (window_start_s to "
                    "window_end_s: the 30 s with the most preys consumed, or the whole trial "
                    "when it is shorter) and over the whole trial; thesis_gap_m: the thesis' "
                    "value, reported for its dynamic sensors only.",
    "conditions": "the best run of each setup, its post-evaluation samples per combination; "
                  "consumed_rescaled: " + RESCALE_NOTE,
    "other_evaluations": "file: RUN_DIR/evaluation_<config stem>.csv (`swarmsense evaluate "
                         "RUN_DIR --config FILE`); config and trial_steps: from its "
                         "_summary.yaml (empty when it does not record them); mean, sd: "
                         "fitness over its samples; task_*: the task count; task_factor: the "
                         "thesis' trial steps / this evaluation's, task_rescaled_mean: task_mean "
                         "x task_factor (1 at the thesis' length: no rescaling); "
                         "largest_combination, largest_task_mean: predator-prey, the task count "
                         "of the combination with the most robots and preys; thesis_*: the "
                         "thesis' value for this config (the scaled arena: ch. 4.2.2) or, for "
                         "the setup's own config, its Table 4.1 / 4.2 value.",
    "transfer_orderings": "from each run's transfer_card.csv (`swarmsense transfer-card "
                          "RUN_DIR`): a run's value in a target is its best genome's mean "
                          "fitness there (pseudo_realities: the mean over the card's "
                          "realities); the first target is the evolved-in fidelity. u, p, a12: "
                          "two-sided Mann-Whitney over the runs' values (n = runs per setup); "
                          "holds: the better setup's mean is larger and p < 0.05.",
    "transfer_tau": "Kendall's tau-b (scipy.stats.kendalltau) between the setups' means over "
                    "runs in the evolved-in fidelity and in the target, per task; 1: the same "
                    "ranking, -1: reversed.",
}


def _uniform(rows, column):
    """The one value of a column over the rows, or None."""
    values = {row[column] for row in rows}
    return values.pop() if len(values) == 1 else None


def header_labels(name, rows):
    """Column labels of a table for people: the rescaled columns name their factor."""
    factor = _uniform(rows, "task_factor") if rows and "task_factor" in rows[0] else None
    times = ("x %.4g" % factor) if isinstance(factor, float) else "x task_factor"
    labels = {"task_factor": "task_factor (thesis trial / ours)"}
    if name == "performance":
        labels.update({
            "task_runs_rescaled_mean": "task_runs RESCALED %s mean ± sd" % times,
            "task_best_rescaled_mean": "task_best RESCALED %s mean ± sd" % times})
    if name == "conditions":
        labels["consumed_rescaled_mean"] = "consumed RESCALED %s mean ± sd" % times
    if name == "scale":
        labels.update({"samples": "samples per genome (ours / thesis)",
                       "steps": "trial steps (ours / thesis)",
                       "trial_s": "trial s (ours / thesis)",
                       "runs": "runs per setup (ours / thesis)",
                       "post_samples": "post-evaluation samples (ours / thesis)"})
    return labels


def compute_text(setups, threads):
    """The compute time of the campaign in words: what was summed, and from where."""
    runs = sum(len(s.runs) for s in setups)
    wall = sum(run.seconds for s in setups for run in s.runs)
    per_generation = sum(g["seconds"] for s in setups for run in s.runs
                         for g in run.generations())
    text = ("Compute: evolution took %.4g s (%.3g h) of wall time summed over the %d runs "
            "(the runs.csv seconds column); the runs' generations.csv seconds columns sum to "
            "%.4g s. " % (wall, wall / 3600, runs, per_generation))
    if threads:
        most = max(threads)
        text += ("The campaign ran with --threads %s (log.txt), so its CPU time is at most "
                 "about %d x %.4g s = %.3g CPU-hours. " %
                 (" and ".join(str(t) for t in threads), most, wall, most * wall / 3600))
    else:
        text += "Its thread count is not recorded (no --threads in log.txt). "
    return text + "Post-evaluation, traces and videos are not included (no time is recorded)."


def scale_summary(rows):
    """One sentence per experiment: our scale beside the thesis'."""
    lines = []
    for row in rows:
        if not row["experiment"]:
            lines.append("%s: %s, not an experiment of the thesis." % (row["setup"], row["scenario"]))
            continue
        lines.append(
            "%s, experiment %s: %s runs of %s genomes x %s samples x %s s trials x %s "
            "generations, post-evaluated on %s samples; the thesis: %s runs of %s x %s x %s s x "
            "%s, on %s." % (row["setup"], row["experiment"], row["runs"], row["population"] or "?",
                            row["samples"] or "?", row["trial_s"] or "?", row["generations"],
                            row["post_samples"], row["thesis_runs"], row["thesis_population"],
                            row["thesis_samples"], row["thesis_trial_s"],
                            row["thesis_generations"], row["thesis_post_samples"]))
        factor = row["task_factor"]
        if isinstance(factor, float) and abs(factor - 1) > 1e-9:
            lines[-1] += (" Task counts are shown as counted and RESCALED x %.4g to the thesis' "
                          "trial length." % factor)
    return lines


def build_tables(setups):
    """Every table that applies to the campaign: name -> rows."""
    tables = {"scale": report_tables.scale_table(setups),
              "performance": report_tables.performance_table(setups),
              "mann_whitney": report_tables.mann_whitney_table(setups)}
    ranges = sensor_range_rows(setups)
    if ranges:
        tables["sensor_range"] = ranges
    conditions = report_tables.condition_table(setups)
    if conditions:
        tables["conditions"] = conditions
    others = report_tables.other_evaluation_table(setups)
    if others:
        tables["other_evaluations"] = others
    # the transfer section, when runs have transfer cards
    cards = transfer_tables.setup_cards(setups)
    orderings = transfer_tables.ordering_rows(setups, cards) if cards else []
    taus = transfer_tables.tau_rows(setups, cards) if cards else []
    if orderings:
        tables["transfer_orderings"] = orderings
    if taus:
        tables["transfer_tau"] = taus
    return tables


GAP_COLUMNS = ["setup", "run", "best_run", "generation", "genome", "fitness", "samples", "steps",
               "gap_mean", "gap_sd"]


def campaign_gaps(setups):
    """The gap per generation (gap_per_generation.py) of every dynamic foraging setup: its best
    run always (replayed where not cached), its other runs where their cache is complete (or
    replayed too when SWARMSENSE_GAP_RUNS=all). [(setup name, [(run label, is best, rows)])]."""
    every = os.environ.get("SWARMSENSE_GAP_RUNS", "best") == "all"
    series = []
    for s in setups:
        if not gap_per_generation.is_dynamic(s.scenario, s.variant):
            continue
        runs = []
        for run in s.runs:
            best = run.run == s.best_run
            rows = gap_per_generation.run_gaps(run.dir, progress=print, replay=best or every)
            if rows:
                runs.append(("run %d" % run.run + (" (best)" if best else ""), best, rows))
        if runs:
            series.append((s.name, runs))
    return series


def gap_csv(series):
    """gap_per_generation.csv of the report: every computed run's rows, by setup and run."""
    rows = []
    for name, runs in series:
        for label, best, gaps in runs:
            number = int(label.split()[1])
            rows += [dict(r, setup=name, run=number, best_run=int(best)) for r in gaps]
    rows.sort(key=lambda r: (r["setup"], r["run"], r["generation"]))
    return table_csv(rows, GAP_COLUMNS)


GAP_CAPTION = ("The dynamic sensor over evolution: sensor range - distance to the closest prey, "
               "mean over post-evaluation sample 0 replayed with each generation's best genome "
               "(genomes/gen_NNNNNN.txt), per dynamic setup; the best run with markers, the "
               "setup's other runs thin where computed (`report/gap_per_generation.py RUN_DIR...` "
               "computes them, or SWARMSENSE_GAP_RUNS=all); dashed: the thesis' 0.112 m "
               "(Figure 3.4); numbers in gap_per_generation.csv")


def build_figures(setups, tables, figures_dir, gaps=None):
    """Every figure that applies to the campaign: list of (name, caption)."""
    note = report_figures.trial_note(setups)
    figures = [(report_figures.boxplots(setups, figures_dir),
                "Post-evaluated fitness per setup (thesis Figures 3.2, 4.3); boxes: quartiles, "
                "median; whiskers: 1.5 IQR; red diamonds: the thesis' mean ± sd where it "
                "reports the setup%s" % ("; " + note if note else "")),
               (report_figures.trajectories(setups, figures_dir),
                "Fitness per generation (thesis Figure 3.3); the band's mean - sd is clipped at "
                "0 (or at the lowest value observed, if below 0)")]
    if "sensor_range" in tables:
        # the dynamic setup with the best run, else the first foraging setup
        rows = tables["sensor_range"]
        dynamic = [r for r in rows if r["variant"] == "dynamic"] or rows
        chosen = max(dynamic, key=lambda r: r["_setup"].best().mean)
        rows, _ = report_figures.sensor_window(chosen["_trace"])
        window = report_figures.window_text(rows, chosen["_trace"])
        reference = (" and, dotted, the distance + the thesis' 0.112 m" if
                     chosen["variant"] == "dynamic" else "")
        figures.append((report_figures.sensor_range(chosen["_setup"], chosen["_trace"],
                                                    figures_dir),
                        "Sensor range vs distance to the closest prey%s over %s (thesis Figure "
                        "3.4: a 30 s window)" % (reference, window)))
    if gaps:
        figures.append((report_figures.gap_per_generation(
            gaps, figures_dir, {s.name: "C%d" % k for k, s in enumerate(setups)}), GAP_CAPTION))
    if "conditions" in tables:
        factors = {r["task_factor"] for r in tables["conditions"]}
        rescaled = any(isinstance(f, float) and abs(f - 1) > 1e-9 for f in factors)
        figures.append((report_figures.conditions(setups, tables["conditions"], figures_dir),
                        "Preys consumed per (robots, preys) combination (thesis Figure 4.5)%s" %
                        ("; counts RESCALED to the thesis' trial length (x %s, thesis trial / "
                         "ours)" % "/".join("%.4g" % f for f in sorted(f for f in factors if f != ""))
                         if rescaled else "")))
    figures.append((report_figures.complexity(setups, figures_dir),
                    "Genome complexity: fitness against genome length per setup (thesis ch. "
                    "3.3.3); error bars mean ± sd over the runs, mean - sd clipped at 0 (or at "
                    "the lowest value observed, if below 0)"))
    return figures


BENCHMARK_CAPTION = ("The optimizer benchmark (scripts/optimizer-benchmark.sh; its numbers in "
                     "optimizer_benchmark.csv beside this campaign): each run's best genome so "
                     "far, post-evaluated, against the evaluations used; median over seeds, band: "
                     "quartiles; dashed: the GA's final median. %s")


def benchmark_figures(campaign_dir, figures_dir):
    """The optimizer benchmark's figure, when the campaign folder holds its numbers."""
    path = os.path.join(campaign_dir, "optimizer_benchmark.csv")
    if not os.path.isfile(path):
        return []
    import optimizer_benchmark_figure
    try:
        rows = optimizer_benchmark_figure.read_rows(path)
    except (KeyError, ValueError) as error:
        raise DataError("%s: not the optimizer benchmark's table (columns %s; %s)" %
                        (path, ",".join(optimizer_benchmark_figure.COLUMNS), error))
    if not rows:
        raise DataError("%s: the optimizer benchmark's table has no rows" % path)
    summary = "; ".join(line.strip() for line in optimizer_benchmark_figure.summary(rows))
    return [(optimizer_benchmark_figure.draw(rows, figures_dir), BENCHMARK_CAPTION % summary)]


def write_report(campaign_dir, out_dir, final_dir):
    """Every table, figure and the page into out_dir (links as seen from final_dir)."""
    setups = load_campaign(campaign_dir)
    import_builders()
    figures_dir = os.path.join(out_dir, "figures")
    os.makedirs(figures_dir)
    # tables as CSV and markdown; the scale first, with the compute time
    tables = build_tables(setups)
    notes = dict(NOTES)
    compute = compute_text(setups, read_threads(campaign_dir))
    notes["scale"] = NOTES["scale"] + " " + compute
    labels = {name: header_labels(name, rows) for name, rows in tables.items()}
    summary = scale_summary(tables["scale"])
    markdown = ["# Campaign report: " + campaign_dir, ""] + summary + [""]
    for name, rows in tables.items():
        write_atomically(os.path.join(out_dir, name + ".csv"), table_csv(rows, TABLES[name]))
        text = (table_markdown(TITLES[name], rows, TABLES[name], labels[name]) + "\n" +
                notes[name] + "\n")
        write_atomically(os.path.join(out_dir, name + ".md"), text)
        markdown.append(text)
    write_atomically(os.path.join(out_dir, "tables.md"), "\n".join(markdown))
    # the dynamic sensor per generation (replays, cached in the run folders)
    gaps = campaign_gaps(setups)
    if gaps:
        write_atomically(os.path.join(out_dir, "gap_per_generation.csv"), gap_csv(gaps))
    # figures, then the page that shows everything
    figures = build_figures(setups, tables, figures_dir, gaps)
    figures += benchmark_figures(campaign_dir, figures_dir)
    page = report_html.page(campaign_dir, final_dir, setups, tables, TABLES, TITLES, notes,
                            figures, labels, summary, compute)
    write_atomically(os.path.join(out_dir, "index.html"), page)
    return tables, figures, sum(1 for s in setups if s.video)


def is_run_dir(folder):
    """A single run's folder (`swarmsense evolve`): generations.csv and no setups.csv."""
    return (not os.path.exists(os.path.join(folder, "setups.csv")) and
            os.path.exists(os.path.join(folder, "generations.csv")))


def check_out_dir(out_dir):
    """DIR may be new, empty, or an earlier report (it is replaced); nothing else."""
    if os.path.lexists(out_dir) and not os.path.isdir(out_dir):
        raise DataError("%s: exists and is not a folder; choose another --out" % out_dir)
    if os.path.isdir(out_dir) and os.listdir(out_dir) and not any(
            os.path.exists(os.path.join(out_dir, f)) for f in ("index.html", "tables.md")):
        raise DataError("%s: exists and is not a report folder (no index.html); choose another "
                        "--out" % out_dir)


def replace_folder(new_dir, out_dir):
    """Renames new_dir over out_dir (the earlier report, if any, is removed after)."""
    old_dir = None
    if os.path.isdir(out_dir):
        old_dir = "%s.old-%d" % (out_dir, os.getpid())
        os.rename(out_dir, old_dir)
    os.rename(new_dir, out_dir)
    if old_dir:
        shutil.rmtree(old_dir, ignore_errors=True)


def write_error_log(text):
    """The traceback of an unexpected failure, in a log file; its path."""
    path = os.path.join(tempfile.gettempdir(), "swarmsense-report-error-%d.log" % os.getpid())
    with open(path, "w") as f:
        f.write(text)
    return path


def on_sigterm(signum, frame):
    """SIGTERM as Ctrl-C (exit 143), so that the temporary folder is removed."""
    raise KeyboardInterrupt(128 + signum)


def main(argv):
    parser = argparse.ArgumentParser(prog="swarmsense report")
    parser.add_argument("campaign_dir")
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    campaign_dir = os.path.normpath(args.campaign_dir)
    out_dir = os.path.normpath(args.out or os.path.join(campaign_dir, "report"))
    new_dir = "%s.tmp-%d" % (out_dir, os.getpid())
    signal.signal(signal.SIGTERM, on_sigterm)
    try:
        # everything into a folder beside DIR, renamed over it once complete
        check_out_dir(out_dir)
        os.makedirs(os.path.dirname(os.path.abspath(out_dir)), exist_ok=True)
        if is_run_dir(campaign_dir):
            import run_report
            tables, figures, videos = run_report.write_run_report(campaign_dir, new_dir, out_dir)
        else:
            tables, figures, videos = write_report(campaign_dir, new_dir, out_dir)
        replace_folder(new_dir, out_dir)
    except DataError as error:
        print("swarmsense: %s" % error, file=sys.stderr)
        return 2
    except KeyboardInterrupt as stop:
        code = stop.args[0] if stop.args else 130
        print("swarmsense: report interrupted by %s; %s is as it was: run `swarmsense report %s` "
              "again" % ("SIGTERM" if code == 143 else "SIGINT", out_dir, campaign_dir),
              file=sys.stderr)
        return code
    except Exception:  # noqa: BLE001 -- one line for the user, the traceback in a log
        try:
            where = " (details in %s)" % write_error_log(traceback.format_exc())
        except OSError:
            where = ""
        print("swarmsense: error: the report failed with an internal error%s" % where,
              file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(new_dir, ignore_errors=True)
    def counted(n, noun):
        return "%d %s%s" % (n, noun, "" if n == 1 else "s")
    print("wrote %s/index.html: %s, %s, %s" % (out_dir, counted(len(tables), "table"),
                                                counted(len(figures), "figure"),
                                                counted(videos, "video")))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
