"""The report's figures (matplotlib, Agg backend), each saved as PNG and SVG."""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from atomic_files import save_figure  # noqa: E402
import palette  # noqa: E402
from report_stats import mean_sd  # noqa: E402
from report_tables import task_factor  # noqa: E402
from scenario_table import fitness_unit  # noqa: E402
from thesis_values import RANGE_GAP_M, thesis_result, thesis_trial_seconds  # noqa: E402

WINDOW_S = 30.0  # Figure 3.4's window

# one marker and line style per line, so that lines that coincide stay visible
MARKERS = "osD^vP*Xph<>"
LINESTYLES = ["-", "--", "-.", ":"]



def _style(k):
    """Marker and line style of the k-th line: hollow markers, each line's smaller than the
    one before, so that lines that coincide all stay visible."""
    return {"marker": MARKERS[k % len(MARKERS)], "linestyle": LINESTYLES[k % len(LINESTYLES)],
            "ms": max(3.0, 9.0 - 1.5 * k), "mfc": "none", "mew": 1.3}


def variant_order(setups):
    """The variants in the order of their first setup, each with that setup's colour and index
    (so that a figure per variant colours ideal, onboard, ... as the figures per setup do)."""
    seen = {}
    for k, s in enumerate(setups):
        seen.setdefault(s.variant, k)
    return [(variant, "C%d" % k, k) for variant, k in seen.items()]


def histogram_bins(values, most=30):
    """Bin edges for a histogram of `values`: one bin per integer, centred on it, when every
    value is an integer (counts such as preys consumed) and there are at most `most` of them
    from the smallest to the largest; else about len / 4 bins (5 to `most`)."""
    values = list(values)
    if values and all(float(v).is_integer() for v in values):
        lo, hi = int(min(values)), int(max(values))
        if hi - lo + 1 <= most:
            return [k - 0.5 for k in range(lo, hi + 2)]
    return min(most, max(5, len(values) // 4))


def _one(values):
    """The one value of a list, or None when they differ or there are none."""
    values = set(values)
    return values.pop() if len(values) == 1 else None


def trial_seconds(setups):
    """Our trial length in seconds when every run of the setups shares one, else None."""
    return _one(run.trial_seconds() for s in setups for run in s.runs)


def fitness_label(setups, prefix="fitness"):
    """The fitness axis label with its unit (the scenarios' row, scenario_table.py) and trial
    length."""
    unit = _one(fitness_unit(s.scenario) for s in setups)
    seconds = trial_seconds(setups)
    what = unit or "see the scenario"
    if seconds:
        what += ", %g s trial" % seconds
    return "%s\n(%s)" % (prefix, what)


def trial_note(setups):
    """"trials: ours 20 s, thesis 300 s; fitness not rescaled" (empty when not known)."""
    ours, thesis = trial_seconds(setups), _one(thesis_trial_seconds(s.scenario) for s in setups)
    if not ours or not thesis:
        return ""
    if abs(ours - thesis) < 1e-9:
        return "trials of %g s, as the thesis'" % ours
    return "trials: ours %g s, thesis %g s; fitness is not rescaled" % (ours, thesis)


def clipped_errors(stats, values):
    """Asymmetric error bars (below, above) of (mean, sd) pairs with mean - sd clipped at 0, or
    at the lowest value observed when that is below 0 (counts cannot fall below 0); and whether
    any bar was clipped."""
    floor = min(0.0, min(values)) if values else 0.0
    below = [min(d, m - floor) if m - d < floor else d for m, d in stats]
    clipped = any(m - d < floor for m, d in stats)
    return [max(b, 0.0) for b in below], [d for _, d in stats], clipped, floor


def clip_text(floors):
    """What the clipped error bars were clipped at, in words."""
    low = min(floors)
    if low == 0:
        return "mean - sd clipped at 0: counts cannot be negative"
    return "mean - sd clipped at %.3g, the lowest value observed" % low


def _save(fig, out_dir, name):
    """Writes NAME.png and NAME.svg (no dates inside, so re-runs give the same files)."""
    save_figure(fig, os.path.join(out_dir, name))
    plt.close(fig)
    return name


def _thesis_markers(ax, setups):
    """The thesis' fitness (mean +- sd) beside the box of each setup the thesis reports."""
    shown = False
    for i, s in enumerate(setups):
        thesis = thesis_result(s)
        if not thesis or not thesis.get("fitness"):
            continue
        mean, sd = thesis["fitness"]
        ax.errorbar([i + 1.3], [mean], yerr=[sd], fmt="D", color="tab:red", ms=6, capsize=4,
                    label=None if shown else "thesis mean ± sd")
        shown = True
    return shown


def boxplots(setups, out_dir):
    """Figures 3.2 / 4.3: post-evaluated fitness per setup, per run and for the best run, with
    the thesis' mean +- sd beside each setup it reports."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(max(10, 2.4 * len(setups) + 5), 4.8))
    names = [s.name for s in setups]
    per_run = [s.run_means() for s in setups]
    left.boxplot(per_run, labels=names, whis=1.5)
    for i, values in enumerate(per_run):
        left.plot([i + 1] * len(values), values, "o", color="tab:blue", alpha=0.5, ms=4)
    left.set_title("each run's best genome:\nmean over its post-evaluation samples", fontsize=9)
    right.boxplot([[r["fitness"] for r in s.best().evaluation()] for s in setups], labels=names,
                  whis=1.5)
    right.set_title("the best run's best genome:\neach post-evaluation sample", fontsize=9)
    long_names = len(setups) > 4 or max(len(n) for n in names) > 12
    for ax in (left, right):
        thesis = _thesis_markers(ax, setups)
        ax.set_xlabel("setup")
        ax.set_ylabel(fitness_label(setups))
        ax.tick_params(axis="x", rotation=30 if long_names else 0)
        ax.grid(axis="y", alpha=0.3)
        if thesis:
            ax.legend(fontsize=7, loc="best")
    note = trial_note(setups)
    if note:
        fig.suptitle(note, fontsize=9)
    fig.tight_layout()
    return _save(fig, out_dir, "fitness_boxplots")


def _generation_columns(setup, column):
    """Per run, the values of `column` of generations.csv."""
    return [[row[column] for row in run.generations()] for run in setup.runs]


def trajectories(setups, out_dir):
    """Figure 3.3: left, the highest generation-best fitness over the runs per generation;
    right, mean +- sd over the runs of the generation-best fitness (mean - sd clipped at 0)."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.6))
    clips = []
    for k, s in enumerate(setups):
        runs = _generation_columns(s, "best")
        length = min(len(r) for r in runs)
        generations = list(range(length))
        style = dict(_style(k), markevery=max(1, length // 12))
        left.plot(generations, [max(r[g] for r in runs) for g in generations], label=s.name,
                  **style)
        stats = [mean_sd(r[g] for r in runs) for g in generations]
        below, above, clipped, floor = clipped_errors(stats, [v for r in runs for v in r])
        clips += [floor] if clipped else []
        means = [m for m, _ in stats]
        line, = right.plot(generations, means, label=s.name, **style)
        right.fill_between(generations, [m - b for m, b in zip(means, below)],
                           [m + a for m, a in zip(means, above)], color=line.get_color(),
                           alpha=0.2)
    left.set_title("highest-scoring genome of each generation\n(best of the runs)", fontsize=9)
    right.set_title("generation-best fitness, mean ± sd over the runs%s" %
                    ("\n(%s)" % clip_text(clips) if clips else ""), fontsize=9)
    for ax in (left, right):
        ax.set_xlabel("generation")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_ylabel(fitness_label(setups, "fitness in evolution"))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    return _save(fig, out_dir, "fitness_trajectories")


def sensor_window(trace):
    """The 30 s of a foraging trace with the most preys consumed (the earliest on ties; the
    whole trace when it is shorter): (rows, mean range - distance over them)."""
    if not trace:
        return [], float("nan")
    dt = trace[1]["time"] - trace[0]["time"] if len(trace) > 1 else 0.1
    width = max(1, int(round(WINDOW_S / dt)))
    if len(trace) <= width:
        rows = trace
    else:
        best_start, best_count = 0, -1
        for start in range(0, len(trace) - width + 1):
            count = trace[start + width - 1]["preys"] - trace[start]["preys"]
            if count > best_count:
                best_start, best_count = start, count
        rows = trace[best_start:best_start + width]
    gap = mean_sd(r["range"] - r["closest_prey"] for r in rows)[0]
    return rows, gap


def window_text(rows, trace):
    """The plotted window of Figure 3.4 in words."""
    if not rows:
        return "no trace"
    dt = trace[1]["time"] - trace[0]["time"] if len(trace) > 1 else 0.1
    span = rows[-1]["time"] - rows[0]["time"] + dt
    if len(rows) == len(trace):
        what = "the whole trial" + (", shorter than the thesis' %g s window" % WINDOW_S
                                    if span < WINDOW_S - 1e-9 else "")
    else:
        what = "the %g s with the most preys consumed" % WINDOW_S
    return "t = %g-%g s (%g s: %s)" % (rows[0]["time"] - dt, rows[-1]["time"], round(span, 6),
                                       what)


def sensor_range(setup, trace, out_dir, which="best run"):
    """Figure 3.4: sensor range and distance to the closest prey over a 30 s window (the whole
    trial when shorter); for the dynamic setup, the thesis' 0.112 m above the distance."""
    rows, gap = sensor_window(trace)
    fig, ax = plt.subplots(figsize=(8.5, 4.2))
    times = [r["time"] for r in rows]
    every = max(1, len(rows) // 25)
    # the sensor's and the preys' colours of the video and the viewer (report/palette.py)
    ax.plot(times, [r["range"] for r in rows], label="sensor range", marker="o", ms=3,
            markevery=every, color=palette.hex("target_sector"))
    ax.plot(times, [r["closest_prey"] for r in rows], label="distance to the closest prey",
            marker="s", ms=3, linestyle="--", markevery=(every // 2, every),
            color=palette.hex("prey"))
    if setup.variant == "dynamic":
        ax.plot(times, [r["closest_prey"] + RANGE_GAP_M for r in rows], color="tab:red",
                linestyle=":", linewidth=1,
                label="thesis: range %.3f m above the distance" % RANGE_GAP_M)
        versus = " (thesis %.3f m)" % RANGE_GAP_M
    else:
        versus = ""
    ax.set_xlabel("time in the trial (s)")
    ax.set_ylabel("distance (m)")
    ax.set_title("%s, %s, post-evaluation sample 0, %s\nmean range - distance %.3f m%s"
                 % (setup.name, which, window_text(rows, trace), gap, versus), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return _save(fig, out_dir, "sensor_range")


def conditions(setups, table, out_dir):
    """Figure 4.5: preys consumed per (robots, preys) combination, box per setup; rescaled to
    the thesis' trial length (a plain factor, shown) where ours differs."""
    pp = [s for s in setups if s.scenario == "predator_prey"]
    combos = sorted({(r["robots"], r["preys"]) for r in table})
    factors = {s.name: task_factor(s, s.best()) for s in pp}
    rescale = any(f is not None and abs(f - 1) > 1e-9 for f in factors.values())
    fig, ax = plt.subplots(figsize=(max(8, 1.4 * len(combos)), 4.6))
    width = 0.8 / max(1, len(pp))
    for k, s in enumerate(pp):
        factor = factors[s.name] if rescale and factors[s.name] is not None else 1.0
        groups = {c: [] for c in combos}
        for r in s.best().evaluation():
            key = (int(r["robots"]), int(r["preys_present"]))
            if key in groups:
                groups[key].append(r["preys"] * factor)
        positions = [i + 1 - 0.4 + width * (k + 0.5) for i in range(len(combos))]
        box = ax.boxplot([groups[c] for c in combos], positions=positions, widths=width * 0.9,
                         patch_artist=True, manage_ticks=False)
        colour = "C%d" % setups.index(s)  # the setup's colour in every other figure
        for patch in box["boxes"]:
            patch.set_facecolor(colour)
            patch.set_alpha(0.6)
        ax.plot([], [], "s", color=colour,
                label=s.name + (" (x %.4g)" % factor if rescale else ""))
    ax.set_xticks(range(1, len(combos) + 1))
    ax.set_xticklabels(["%d robots\n%d preys" % c for c in combos], fontsize=8)
    ours = trial_seconds(pp)
    thesis = thesis_trial_seconds("predator_prey")
    if rescale:
        ax.set_ylabel("preys consumed per trial, RESCALED\nto the thesis' %g s (x thesis / our "
                      "trial length)" % thesis)
        title = "best run of each setup, post-evaluation; counts of our %s s trials rescaled" % (
            "%g" % ours if ours else "?")
    else:
        ax.set_ylabel("preys consumed per %s trial" % ("%g s" % ours if ours else ""))
        title = "best run of each setup, post-evaluation"
    ax.set_title(title, fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return _save(fig, out_dir, "preys_per_combination")


def complexity(setups, out_dir):
    """Genome complexity: post-evaluated fitness (mean +- sd over runs, mean - sd clipped at 0)
    against genome length, one colour and marker per variant, each point named by its setup."""
    fig, ax = plt.subplots(figsize=(8.5, 4.6))
    clips = []
    for variant, colour, k in variant_order(setups):
        mine = sorted((s for s in setups if s.variant == variant), key=lambda s: s.genes)
        stats = [mean_sd(s.run_means()) for s in mine]
        below, above, clipped, floor = clipped_errors(stats,
                                                      [v for s in mine for v in s.run_means()])
        clips += [floor] if clipped else []
        ax.errorbar([s.genes for s in mine], [m for m, _ in stats], yerr=[below, above],
                    capsize=3, color=colour, label=variant, **_style(k))
        for s, (m, _) in zip(mine, stats):
            ax.annotate(s.name, (s.genes, m), textcoords="offset points", xytext=(4, 4),
                        fontsize=7)
    ax.set_xlabel("genome length (genes)")
    ax.set_ylabel(fitness_label(setups, "post-evaluated fitness"))
    ax.set_title("genome complexity per setup: mean ± sd over the runs%s" %
                 ("\n(%s)" % clip_text(clips) if clips else ""), fontsize=9)
    ax.grid(alpha=0.3)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.margins(x=0.15, y=0.15)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    return _save(fig, out_dir, "genome_complexity")


def gap_per_generation(series, out_dir, colours=None):
    """The dynamic sensor over evolution (issue 14, req. 4): per setup, the mean range - distance
    to the closest prey of each generation's best genome on a fixed post-evaluation trial; the
    best run with markers, other runs computed (cached) thin in the same colour; the thesis'
    0.112 m dashed. series: [(setup name, [(run label, is best, rows)])]; colours: each setup's
    colour in the other figures (default C0, C1, ... in series order)."""
    fig, ax = plt.subplots(figsize=(9, 4.6))
    for k, (name, runs) in enumerate(series):
        colour = (colours or {}).get(name, "C%d" % k)
        for label, best, rows in sorted(runs, key=lambda r: r[1]):
            generations = [r["generation"] for r in rows]
            gaps = [r["gap_mean"] for r in rows]
            if best:
                ax.plot(generations, gaps, color=colour, label="%s, %s" % (name, label),
                        markevery=max(1, len(rows) // 15), **_style(k))
            else:
                ax.plot(generations, gaps, color=colour, linewidth=0.7, alpha=0.35)
        if any(not best for _, best, _ in runs):
            ax.plot([], [], color=colour, linewidth=0.7, alpha=0.35,
                    label="%s, other runs (%d)" % (name, sum(1 for _, b, _ in runs if not b)))
    ax.axhline(RANGE_GAP_M, color="tab:red", linestyle="--", linewidth=1.2,
               label="thesis: %.3f m (Figure 3.4, evolved controller)" % RANGE_GAP_M)
    ax.axhline(0.0, color="0.4", linestyle=":", linewidth=0.8,
               label="0: range = distance (below, the closest prey is out of range)")
    ax.set_xlabel("generation")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylabel("sensor range - distance to the closest prey (m)\nmean over the trial")
    ax.set_title("each generation's best genome, replayed on post-evaluation sample 0",
                 fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    return _save(fig, out_dir, "gap_per_generation")


def fitness_curves(name, generations, unit, out_dir):
    """A single run's fitness in evolution: best, mean (+- sd band, clipped as the other
    figures) and worst genome of each generation."""
    fig, ax = plt.subplots(figsize=(8.5, 4.4))
    x = [int(g["generation"]) for g in generations]
    every = max(1, len(x) // 15)
    ax.plot(x, [g["best"] for g in generations], label="best genome", markevery=every,
            **_style(0))
    means = [g["mean"] for g in generations]
    stats = [(g["mean"], g["sd"]) for g in generations]
    below, above, clipped, floor = clipped_errors(stats, [g["worst"] for g in generations])
    line, = ax.plot(x, means, label="mean over the population (band: ± sd)", markevery=every,
                    **_style(1))
    ax.fill_between(x, [m - b for m, b in zip(means, below)],
                    [m + a for m, a in zip(means, above)], color=line.get_color(), alpha=0.2)
    ax.plot(x, [g["worst"] for g in generations], label="worst genome", markevery=every,
            **_style(2))
    ax.set_xlabel("generation")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_ylabel("fitness in evolution\n(%s)" % unit)
    ax.set_title("%s: fitness per generation (generations.csv)%s" %
                 (name, "\n(%s)" % clip_text([floor]) if clipped else ""), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return _save(fig, out_dir, "fitness_curves")


def archive_heatmap(name, rows, grid, ranges, unit, out_dir):
    """MAP-Elites' archive (archive.csv): the elite's fitness in each cell of the 2-D grid over
    the first two descriptor axes; empty cells blank. `ranges`: each axis' (lo, hi)."""
    import numpy as np
    cells = np.full((grid[1], grid[0]), np.nan)
    for r in rows:
        cells[int(r["y_bin"]), int(r["x_bin"])] = r["fitness"]
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    (x0, x1), (y0, y1) = ranges
    image = ax.imshow(cells, origin="lower", aspect="auto", extent=(x0, x1, y0, y1),
                      cmap="viridis", interpolation="nearest")
    fig.colorbar(image, ax=ax, label="elite's fitness in evolution\n(%s)" % unit)
    ax.set_xlabel(rows[0]["x_name"] if rows else "descriptor 1")
    ax.set_ylabel(rows[0]["y_name"] if rows else "descriptor 2")
    ax.set_title("%s: MAP-Elites archive, %d of %d cells filled (archive.csv)" %
                 (name, len(rows), grid[0] * grid[1]), fontsize=9)
    fig.tight_layout()
    return _save(fig, out_dir, "archive_heatmap")


def evaluation_histogram(name, fitness, unit, out_dir):
    """A single run's post-evaluation: histogram of the best genome's fitness per sample, its
    mean dashed."""
    fig, ax = plt.subplots(figsize=(8, 4.2))
    bins = histogram_bins(fitness)
    ax.hist(fitness, bins=bins, color="tab:blue", alpha=0.7, edgecolor="white")
    if not isinstance(bins, int):
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    mean, sd = mean_sd(fitness)
    ax.axvline(mean, color="black", linestyle="--", label="mean %.4g ± %.3g (sd)" % (mean, sd))
    ax.set_xlabel("post-evaluated fitness (%s)" % unit)
    ax.set_ylabel("samples")
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_title("%s: best genome on %d post-evaluation samples (evaluation.csv)" %
                 (name, len(fitness)), fontsize=9)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return _save(fig, out_dir, "evaluation_histogram")
