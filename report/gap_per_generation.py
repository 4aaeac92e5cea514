#!/usr/bin/python3
"""The dynamic sensor's behaviour over evolution (issue 14, requirement 4): for each generation's
best genome of a run (RUN_DIR/genomes/gen_NNNNNN.txt), the mean over a post-evaluation trial of
the sensor range minus the distance to the closest prey -- "the gap", thesis Figure 3.4: 0.112 m
for its evolved dynamic controller.

Each genome is replayed with `swarmsense replay RUN_DIR --genome FILE --sample K --trace CSV`
on the same post-evaluation samples (0 .. samples-1, default sample 0 only), so generations are
compared on the same trial. Results are cached in RUN_DIR/gap_per_generation.csv:

    generation,genome,fitness,samples,steps,gap_mean,gap_sd

`genome` the genome file (relative to RUN_DIR), `fitness` its fitness during evolution (from the
file's header; a cached row whose genome or fitness differ is replayed again), `samples` the
post-evaluation samples replayed, `steps` the trace rows over them, `gap_mean` and `gap_sd` the
mean and sd (n - 1) of range - closest_prey over those rows. A re-run replays only generations
not in the cache, so it is free once a run is done. Only foraging runs of the dynamic setup have
a range to speak of; `is_dynamic` tells.

    /usr/bin/python3 report/gap_per_generation.py RUN_DIR [RUN_DIR...] [--samples N]

fills the caches of the given runs (e.g. every run of a campaign, in the background), which the
report then plots beside the best runs it computes itself.
"""

import sys

sys.dont_write_bytecode = True  # nothing written into the source folder

import csv  # noqa: E402
import io  # noqa: E402
import math  # noqa: E402
import os  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
import tempfile  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from campaign_data import GENERATIONS_HEADER, DataError, read_csv, read_numeric_csv  # noqa: E402

CACHE = "gap_per_generation.csv"
COLUMNS = ["generation", "genome", "fitness", "samples", "steps", "gap_mean", "gap_sd"]
SAVE_EVERY = 10  # replays between cache writes, so an interrupted report keeps its work


def swarmsense_binary():
    """The swarmsense binary to replay with: the one that runs the report (`swarmsense report`
    sets SWARMSENSE_EXE), else the source folder's build/release/swarmsense; None if neither."""
    given = os.environ.get("SWARMSENSE_EXE")
    if given and os.access(given, os.X_OK):
        return given
    built = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "build",
                         "release", "swarmsense")
    return built if os.access(built, os.X_OK) else None


def genome_path(generation):
    """A generation's best genome, relative to the run folder (src/run/run_dir.cc)."""
    return os.path.join("genomes", "gen_%06d.txt" % generation)


def genome_fitness(path):
    """The `fitness:` of a genome file's header, as written (text)."""
    try:
        with open(path) as f:
            for line in f:
                if line.startswith("fitness:"):
                    return line.split(":", 1)[1].strip()
                if line.startswith("genes:"):
                    break
    except OSError as error:
        raise DataError("%s: cannot read (%s)" % (path, error.strerror or error))
    raise DataError("%s: no 'fitness:' line in the genome's header" % path)


def is_dynamic(scenario, variant):
    """Whether a run has a dynamic range (foraging, setup `dynamic`)."""
    return scenario == "foraging" and variant == "dynamic"


def trace_gaps(path):
    """range - closest_prey of every row of a replay trace."""
    gaps = []
    for row in read_csv(path, (["step", "time"], [])):
        try:
            gaps.append(float(row["range"]) - float(row["closest_prey"]))
        except ValueError:
            raise DataError("%s: range or closest_prey is not a number" % row.where)
    return gaps


def replay_trace(binary, run_dir, genome, sample, trace):
    """Replays post-evaluation sample `sample` of `genome` in the run's config, trace into
    `trace`; DataError with replay's message if it fails."""
    command = [binary, "replay", run_dir, "--genome", genome, "--sample", str(sample),
               "--trace", trace]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                          universal_newlines=True)
    if done.returncode != 0:
        said = (done.stderr.strip().splitlines() or ["no message"])[-1]
        raise DataError("%s: replaying %s failed (exit %d): %s" %
                        (run_dir, genome, done.returncode, said[:300]))


def mean_sd(values):
    """Mean and sd (n - 1; 0 for one value) of a list."""
    n = len(values)
    if n == 0:
        return float("nan"), float("nan")
    mean = math.fsum(values) / n
    sd = math.sqrt(math.fsum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return mean, sd


def read_cache(run_dir):
    """The cached rows of a run, generation -> row (numbers as numbers); {} without a cache or
    with one that is not in the documented form (it is then recomputed)."""
    path = os.path.join(run_dir, CACHE)
    if not os.path.exists(path):
        return {}
    try:
        rows = read_csv(path, (COLUMNS, []))
        cache = {}
        for row in rows:
            cache[int(row["generation"])] = {
                "generation": int(row["generation"]), "genome": row["genome"],
                "fitness": row["fitness"], "samples": int(row["samples"]),
                "steps": int(row["steps"]), "gap_mean": float(row["gap_mean"]),
                "gap_sd": float(row["gap_sd"])}
        return cache
    except (DataError, ValueError):
        return {}


def cache_text(rows):
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(COLUMNS)
    for row in rows:
        writer.writerow([repr(row[c]) if isinstance(row[c], float) else row[c] for c in COLUMNS])
    return out.getvalue()


def write_cache(run_dir, rows):
    """Writes the cache atomically; False (and nothing written) when the folder is read-only."""
    path = os.path.join(run_dir, CACHE)
    tmp = "%s.tmp-%d" % (path, os.getpid())
    try:
        with open(tmp, "w", newline="") as f:
            f.write(cache_text(rows))
        os.replace(tmp, path)
        return True
    except OSError:
        try:
            os.remove(tmp)
        except OSError:
            pass
        return False


def run_gaps(run_dir, samples=1, binary=None, progress=None, replay=True):
    """The gap of every generation's best genome of a run, one row per generation (COLUMNS),
    from the cache where it holds the generation's genome, else replayed (and cached). None
    when a generation's genome file is gone and the cache does not hold it (results may keep
    the cache without the genomes), or, with replay=False, unless the cache holds every
    generation."""
    generations = [int(g["generation"]) for g in
                   read_numeric_csv(os.path.join(run_dir, "generations.csv"), GENERATIONS_HEADER)]
    cache = read_cache(run_dir)
    rows, missing = [], []
    for generation in generations:
        genome = genome_path(generation)
        cached = cache.get(generation)
        if not os.path.exists(os.path.join(run_dir, genome)):
            # results keep the cache, not every generation's genome: trust it, else give up
            if cached and cached["genome"] == genome and cached["samples"] == samples:
                rows.append(cached)
                continue
            return None
        fitness = genome_fitness(os.path.join(run_dir, genome))
        if (cached and cached["genome"] == genome and cached["fitness"] == fitness and
                cached["samples"] == samples):
            rows.append(cached)
        else:
            rows.append(None)
            missing.append((len(rows) - 1, generation, genome, fitness))
    if not missing:
        return rows
    if not replay:
        return None
    binary = binary or swarmsense_binary()
    if not binary:
        raise DataError("%s: cannot compute the gap per generation: no swarmsense binary "
                        "(run `swarmsense report`, or set SWARMSENSE_EXE)" % run_dir)
    if progress:
        progress("gap per generation: replaying %d genomes of %s (sample%s %s)" %
                 (len(missing), run_dir, "s" if samples > 1 else "",
                  "0" if samples == 1 else "0-%d" % (samples - 1)))
    work = tempfile.mkdtemp(prefix="swarmsense-gap-")
    writable = True
    try:
        for done, (index, generation, genome, fitness) in enumerate(missing, 1):
            gaps = []
            for sample in range(samples):
                trace = os.path.join(work, "trace_%d.csv" % sample)
                replay_trace(binary, run_dir, os.path.join(run_dir, genome), sample, trace)
                gaps += trace_gaps(trace)
            mean, sd = mean_sd(gaps)
            rows[index] = {"generation": generation, "genome": genome, "fitness": fitness,
                           "samples": samples, "steps": len(gaps), "gap_mean": mean,
                           "gap_sd": sd}
            if writable and (done % SAVE_EVERY == 0 or done == len(missing)):
                writable = write_cache(run_dir, [r for r in rows if r is not None])
        if not writable and progress:
            progress("gap per generation: %s is not writable; the gaps are not cached" % run_dir)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return rows


def main(argv):
    import argparse
    parser = argparse.ArgumentParser(prog="gap_per_generation.py",
                                     description="fill RUN_DIR/gap_per_generation.csv")
    parser.add_argument("run_dirs", nargs="+")
    parser.add_argument("--samples", type=int, default=1)
    args = parser.parse_args(argv)
    try:
        for run_dir in args.run_dirs:
            rows = run_gaps(os.path.normpath(run_dir), args.samples, progress=print)
            if rows is None:
                print("%s: skipped: genomes/ lacks a generation the cache does not hold" %
                      run_dir)
                continue
            print("%s: %d generations, last gap %.4g m" %
                  (run_dir, len(rows), rows[-1]["gap_mean"] if rows else float("nan")))
    except DataError as error:
        print("swarmsense: %s" % error, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
