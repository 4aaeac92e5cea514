"""The report's figures (matplotlib, Agg backend), each saved as PNG and SVG."""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from report_stats import mean_sd  # noqa: E402
from thesis_values import RANGE_GAP_M  # noqa: E402

WINDOW_S = 30.0  # Figure 3.4's window


def _save(fig, out_dir, name):
    """Writes NAME.png and NAME.svg (no dates inside, so re-runs give the same files)."""
    paths = []
    for ext in ("png", "svg"):
        path = os.path.join(out_dir, name + "." + ext)
        tmp = path + ".tmp." + ext
        fig.savefig(tmp, dpi=110, bbox_inches="tight",
                    metadata={"Date": None} if ext == "svg" else {"Software": None})
        os.replace(tmp, path)
        paths.append(path)
    plt.close(fig)
    return name


def boxplots(setups, out_dir):
    """Figures 3.2 / 4.3: post-evaluated fitness per setup, per run and for the best run."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(max(8, 1.2 * len(setups) + 4), 4.2))
    names = [s.name for s in setups]
    per_run = [s.run_means() for s in setups]
    left.boxplot(per_run, labels=names, whis=1.5)
    for i, values in enumerate(per_run):
        left.plot([i + 1] * len(values), values, "o", color="tab:blue", alpha=0.5, ms=4)
    left.set_title("each run's best genome (mean of its post-evaluation)", fontsize=9)
    right.boxplot([[r["fitness"] for r in s.best().evaluation()] for s in setups], labels=names,
                  whis=1.5)
    right.set_title("best run's best genome (each post-evaluation sample)", fontsize=9)
    for ax in (left, right):
        ax.set_ylabel("fitness")
        ax.tick_params(axis="x", rotation=45 if len(setups) > 4 else 0)
        ax.grid(axis="y", alpha=0.3)
    return _save(fig, out_dir, "fitness_boxplots")


def _generation_columns(setup, column):
    """Per run, the values of `column` of generations.csv."""
    return [[row[column] for row in run.generations()] for run in setup.runs]


def trajectories(setups, out_dir):
    """Figure 3.3: left, the highest generation-best fitness over the runs per generation;
    right, mean +- sd over the runs of the generation-best fitness."""
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for s in setups:
        runs = _generation_columns(s, "best")
        length = min(len(r) for r in runs)
        generations = list(range(length))
        left.plot(generations, [max(r[g] for r in runs) for g in generations], label=s.name)
        stats = [mean_sd(r[g] for r in runs) for g in generations]
        means = [m for m, _ in stats]
        line, = right.plot(generations, means, label=s.name)
        right.fill_between(generations, [m - d for m, d in stats], [m + d for m, d in stats],
                           color=line.get_color(), alpha=0.2)
    left.set_title("highest-scoring genome of each generation (best of the runs)", fontsize=9)
    right.set_title("generation-best fitness, mean +- sd over the runs", fontsize=9)
    for ax in (left, right):
        ax.set_xlabel("generation")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_ylabel("fitness (evolution samples)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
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


def sensor_range(setup, trace, out_dir):
    """Figure 3.4: sensor range and distance to the closest prey over a 30 s window."""
    rows, gap = sensor_window(trace)
    fig, ax = plt.subplots(figsize=(8, 3.8))
    times = [r["time"] for r in rows]
    ax.plot(times, [r["range"] for r in rows], label="sensor range")
    ax.plot(times, [r["closest_prey"] for r in rows], label="distance to the closest prey")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("m")
    ax.set_title("%s, best run, post-evaluation sample 0: mean range - distance %.3f m "
                 "(thesis %.3f m)" % (setup.name, gap, RANGE_GAP_M), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend()
    return _save(fig, out_dir, "sensor_range")


def conditions(setups, table, out_dir):
    """Figure 4.5: preys consumed per (robots, preys) combination, box per setup."""
    pp = [s for s in setups if s.scenario == "predator_prey"]
    combos = sorted({(r["robots"], r["preys"]) for r in table})
    fig, ax = plt.subplots(figsize=(max(8, 1.4 * len(combos)), 4.2))
    width = 0.8 / max(1, len(pp))
    for k, s in enumerate(pp):
        groups = {c: [] for c in combos}
        for r in s.best().evaluation():
            key = (int(r["robots"]), int(r["preys_present"]))
            if key in groups:
                groups[key].append(r["preys"])
        positions = [i + 1 - 0.4 + width * (k + 0.5) for i in range(len(combos))]
        box = ax.boxplot([groups[c] for c in combos], positions=positions, widths=width * 0.9,
                         patch_artist=True, manage_ticks=False)
        colour = "C%d" % k
        for patch in box["boxes"]:
            patch.set_facecolor(colour)
            patch.set_alpha(0.6)
        ax.plot([], [], "s", color=colour, label=s.name)
    ax.set_xticks(range(1, len(combos) + 1))
    ax.set_xticklabels(["%d robots\n%d preys" % c for c in combos], fontsize=8)
    ax.set_ylabel("preys consumed")
    ax.set_title("best run of each setup, post-evaluation")
    ax.grid(axis="y", alpha=0.3)
    ax.legend()
    return _save(fig, out_dir, "preys_per_combination")


def complexity(setups, out_dir):
    """Genome complexity: post-evaluated fitness (mean +- sd over runs) against genome length,
    one colour per variant, each point named by its setup."""
    fig, ax = plt.subplots(figsize=(8, 4.2))
    variants = sorted({s.variant for s in setups})
    for k, variant in enumerate(variants):
        mine = sorted((s for s in setups if s.variant == variant), key=lambda s: s.genes)
        stats = [mean_sd(s.run_means()) for s in mine]
        ax.errorbar([s.genes for s in mine], [m for m, _ in stats], yerr=[d for _, d in stats],
                    fmt="o-", capsize=3, color="C%d" % k, label=variant)
        for s, (m, _) in zip(mine, stats):
            ax.annotate(s.name, (s.genes, m), textcoords="offset points", xytext=(4, 4),
                        fontsize=7)
    ax.set_xlabel("genome length (genes)")
    ax.set_ylabel("post-evaluated fitness (mean +- sd over runs)")
    ax.set_title("genome complexity per setup")
    ax.grid(alpha=0.3)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.margins(x=0.15, y=0.15)
    ax.legend(loc="best")
    return _save(fig, out_dir, "genome_complexity")
