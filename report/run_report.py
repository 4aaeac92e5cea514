"""`swarmsense report RUN_DIR` on a single run (a folder of `swarmsense evolve`: generations.csv
and no setups.csv): the run's scale, fitness curves, post-evaluation histogram, the Figure
3.4-style trace of post-evaluation sample 0 and, for a dynamic foraging run, the gap per
generation (gap_per_generation.py).

Reads RUN_DIR/config.yaml, generations.csv, evaluation.csv (if present), best_trace.csv or
trace.csv (if present; else best.txt is replayed on sample 0 into DIR/trace.csv) and the
generation genomes; writes DIR: index.html, tables.md, run.csv/.md, gap_per_generation.csv
(dynamic runs), trace.csv (when replayed) and figures/*.png, *.svg.
"""

import csv
import html
import io
import os

import gap_per_generation
import report_figures
import report_html
import scenario_table
from campaign_data import (EVALUATION_HEADER, GENERATIONS_HEADER, TRACE_HEADER, DataError,
                           read_numeric_csv, read_yaml)
from report_format import display_columns
from report_stats import mean_sd
from thesis_values import RANGE_GAP_M, thesis_trial_seconds

COLUMNS = ["run", "scenario", "variant", "population", "samples", "steps", "trial_s",
           "thesis_trial_s", "generations", "best_generation", "best_fitness", "post_samples",
           "post_failed", "post_mean", "post_sd", "gap_trace_m", "thesis_gap_m",
           "gap_last_generation_m"]

NOTE = ("population: genomes per generation; samples: trials per genome per generation; steps "
        "and trial_s: trial length (0.1 s control steps; config.yaml); generations: rows of "
        "generations.csv; best_generation, best_fitness: the highest generation-best fitness in "
        "evolution; post_*: the best genome's post-evaluation (evaluation.csv; empty without "
        "one); gap_trace_m: sensor range - distance to the closest prey, mean over the trace of "
        "post-evaluation sample 0; gap_last_generation_m: the same for the last generation's "
        "best genome (gap_per_generation.csv); thesis_gap_m: 0.112 m (Figure 3.4), reported "
        "for dynamic sensors only.")


def _write(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        f.write(text)
    os.replace(tmp, path)


def _cell(value):
    return repr(value) if isinstance(value, float) else str(value)


def _number(config, key):
    try:
        return float(config[key]) if key in config else ""
    except ValueError:
        raise DataError("config.yaml: %s '%s' is not a number" % (key, config[key][:40]))


def _archive(run_dir, config):
    """MAP-Elites' archive.csv as (rows, grid, axis ranges), or None without one. Rows carry
    x_bin, y_bin, fitness and the axes' names; the grid comes from config.yaml's evolution.grid,
    the axis ranges from the scenario (foraging: range 0..sensors.prey.range m, opening
    0..sensors.prey.opening_deg)."""
    path = os.path.join(run_dir, "archive.csv")
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    if not table or len(table[0]) < 6 or table[0][0] != "cell":
        raise DataError("%s: not a MAP-Elites archive (header %s)" % (path, table[:1]))
    header = table[0]
    rows = []
    for line, cells in enumerate(table[1:], 2):
        if len(cells) != len(header):
            raise DataError("%s:%d: %d fields, the header has %d" %
                            (path, line, len(cells), len(header)))
        try:
            rows.append({"x_bin": int(cells[1]), "y_bin": int(cells[2]),
                         "fitness": float(cells[3]), "x_name": header[4], "y_name": header[5]})
        except ValueError:
            raise DataError("%s:%d: a bin or fitness that is no number" % (path, line))
    try:
        grid = [int(v) for v in config.get("evolution.grid", "[10, 10]").strip("[]").split(",")]
        ranges = [(0.0, float(config.get("sensors.prey.range", "3"))),
                  (0.0, float(config.get("sensors.prey.opening_deg", "90")))]
    except ValueError:
        raise DataError("config.yaml: evolution.grid or sensors.prey is not numbers")
    if len(grid) != 2:
        raise DataError("config.yaml: evolution.grid must have 2 cell counts for the heatmap")
    return rows, grid, ranges


def _trace(run_dir, scenario, out_dir):
    """The run's trace of post-evaluation sample 0: (rows, where it came from), or (None, why
    not)."""
    if scenario != "foraging":
        return None, "the Figure 3.4 trace is of experiment A (foraging) only"
    for name in ("best_trace.csv", "trace.csv"):
        path = os.path.join(run_dir, name)
        if os.path.exists(path):
            return read_numeric_csv(path, TRACE_HEADER), name
    best = os.path.join(run_dir, "best.txt")
    if not os.path.exists(best):
        return None, "no best.txt to replay"
    binary = gap_per_generation.swarmsense_binary()
    if not binary:
        return None, "no swarmsense binary to replay best.txt with"
    path = os.path.join(out_dir, "trace.csv")
    gap_per_generation.replay_trace(binary, run_dir, best, 0, path)
    return read_numeric_csv(path, TRACE_HEADER), "best.txt replayed on sample 0 (trace.csv)"


def write_run_report(run_dir, out_dir, final_dir):
    """The run's report into out_dir; (tables, figures, videos) as the campaign report's."""
    config_path = os.path.join(run_dir, "config.yaml")
    config = read_yaml(config_path) if os.path.exists(config_path) else {}
    scenario, variant = config.get("scenario", ""), config.get("setup", "")
    generations = read_numeric_csv(os.path.join(run_dir, "generations.csv"), GENERATIONS_HEADER)
    if not generations:
        raise DataError("%s/generations.csv: holds no generation" % run_dir)
    evaluation_path = os.path.join(run_dir, "evaluation.csv")
    evaluation = (read_numeric_csv(evaluation_path, EVALUATION_HEADER)
                  if os.path.exists(evaluation_path) else None)
    figures_dir = os.path.join(out_dir, "figures")
    os.makedirs(figures_dir)
    name = os.path.basename(os.path.abspath(run_dir))
    unit = scenario_table.fitness_unit(scenario) or "see the scenario"
    steps, dt = _number(config, "trial.steps"), _number(config, "trial.control_dt")
    trial_s = steps * dt if steps != "" and dt != "" else ""
    if trial_s != "":
        unit += ", %g s trial" % trial_s
    dynamic = gap_per_generation.is_dynamic(scenario, variant)

    # the trace of sample 0 and the gap per generation
    trace, trace_from = _trace(run_dir, scenario, out_dir)
    gaps = gap_per_generation.run_gaps(run_dir, progress=print) if dynamic else None
    if gaps:
        _write(os.path.join(out_dir, "gap_per_generation.csv"),
               gap_per_generation.cache_text(gaps))

    # the summary table
    best = max(generations, key=lambda g: g["best"])  # the first on ties
    fitness = [r["fitness"] for r in evaluation if not r["failed"]] if evaluation else []
    post_mean, post_sd = mean_sd(fitness) if fitness else ("", "")
    thesis_s = thesis_trial_seconds(scenario)
    row = {"run": name, "scenario": scenario, "variant": variant,
           "population": _number(config, "evolution.population"),
           "samples": _number(config, "evolution.samples"), "steps": steps,
           "trial_s": trial_s, "thesis_trial_s": thesis_s if thesis_s else "",
           "generations": len(generations), "best_generation": int(best["generation"]),
           "best_fitness": best["best"], "post_samples": len(evaluation) if evaluation else "",
           "post_failed": int(sum(r["failed"] for r in evaluation)) if evaluation else "",
           "post_mean": post_mean, "post_sd": post_sd,
           "gap_trace_m": (mean_sd([r["range"] - r["closest_prey"] for r in trace])[0]
                           if trace else ""),
           "thesis_gap_m": RANGE_GAP_M if dynamic else "",
           "gap_last_generation_m": gaps[-1]["gap_mean"] if gaps else ""}
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    writer.writerow([_cell(row[c]) for c in COLUMNS])
    _write(os.path.join(out_dir, "run.csv"), out.getvalue())
    shown = display_columns(COLUMNS)
    markdown = ("## Run %s\n\n| %s |\n|%s\n| %s |\n\n%s\n" %
                (name, " | ".join(label for label, _ in shown), "---|" * len(shown),
                 " | ".join(cell(row) for _, cell in shown), NOTE))
    _write(os.path.join(out_dir, "run.md"), markdown)
    _write(os.path.join(out_dir, "tables.md"), "# Run report: %s\n\n%s" % (run_dir, markdown))

    # figures
    figures = [(report_figures.fitness_curves(name, generations, unit, figures_dir),
                "Fitness in evolution per generation (generations.csv): the best genome, the "
                "population's mean ± sd (band clipped at 0, or at the worst value when that is "
                "below 0) and the worst genome")]
    notes = []
    if fitness:
        figures.append((report_figures.evaluation_histogram(name, fitness, unit, figures_dir),
                        "Post-evaluation of the run's best genome (evaluation.csv): fitness per "
                        "sample, its mean dashed"))
    else:
        notes.append("No post-evaluation (evaluation.csv): run `swarmsense evaluate %s`." %
                     run_dir)
    if trace:
        setup = type("RunSetup", (), {"name": name, "variant": variant})()
        rows, _ = report_figures.sensor_window(trace)
        window = report_figures.window_text(rows, trace)
        figures.append((report_figures.sensor_range(setup, trace, figures_dir, "best genome"),
                        "Sensor range vs distance to the closest prey%s over %s, post-evaluation "
                        "sample 0 of best.txt (from %s; thesis Figure 3.4: a 30 s window)" %
                        (" and, dotted, the distance + the thesis' 0.112 m" if dynamic else "",
                         window, trace_from)))
    else:
        notes.append("No Figure 3.4 trace: %s." % trace_from)
    archive = _archive(run_dir, config)
    if archive:
        figures.append((report_figures.archive_heatmap(name, *archive, unit, figures_dir),
                        "MAP-Elites' archive at the end of evolution (archive.csv): each cell of "
                        "the descriptor grid coloured by its elite's fitness in evolution"))
    if gaps:
        series = [(name, [("each generation's best genome", True, gaps)])]
        figures.append((report_figures.gap_per_generation(series, figures_dir),
                        "The dynamic sensor over evolution: sensor range - distance to the "
                        "closest prey, mean over post-evaluation sample 0 replayed with each "
                        "generation's best genome; dashed: the thesis' 0.112 m (Figure 3.4); "
                        "numbers in gap_per_generation.csv (cached in the run folder)"))
    elif dynamic:
        notes.append("No gap per generation: genomes/ lacks a generation's genome and "
                     "gap_per_generation.csv does not hold it.")
    else:
        notes.append("No gap per generation: a %s run has no dynamic range (dynamic foraging "
                     "runs only)." % (("%s %s" % (scenario, variant)).strip() or "non-foraging"))

    # the page
    parts = ["<!DOCTYPE html>\n<html><head><meta charset='utf-8'>",
             "<title>swarmsense run report</title>", report_html.STYLE, "</head><body>",
             "<h1>Run report: %s</h1>" % html.escape(name),
             "<p>One evolutionary run (%s); the thesis' values (Rodrigues 2015) where they "
             "apply.</p>" % html.escape(run_dir),
             report_html._table("Run %s" % name, [row], COLUMNS, level="h2"),
             "<p>%s <a href='run.csv'>run.csv</a> &middot; <a href='run.md'>run.md</a>%s</p>" %
             (html.escape(NOTE), " &middot; <a href='gap_per_generation.csv'>"
              "gap_per_generation.csv</a>" if gaps else "")]
    parts.extend("<p>%s</p>" % html.escape(n) for n in notes)
    parts.append("<h2>Figures</h2>")
    parts.extend(report_html._figure(f, caption) for f, caption in figures)
    video = os.path.join(run_dir, "best.mp4")
    if os.path.isfile(video):
        parts.append("<h2>Video</h2>")
        parts.append('<figure><video controls muted preload="auto" width="480" src="%s"></video>'
                     '<figcaption>best.mp4 of the run folder</figcaption></figure>'
                     % html.escape(os.path.relpath(video, final_dir)))
    parts.append(report_html.LOAD_STATUS)
    parts.append(report_html.LOAD_CHECK)
    parts.append("</body></html>\n")
    _write(os.path.join(out_dir, "index.html"), "\n".join(parts))
    return {"run": [row]}, figures, 1 if os.path.isfile(video) else 0
