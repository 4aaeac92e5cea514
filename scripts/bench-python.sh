#!/usr/bin/env bash
# The Python module's speed against the command line's (docs/python.md, docs/performance.md):
# 1. exp.evaluate's trials per second against `swarmsense evolve`'s on the same batch
#    (generation 0 of the same population, samples and trial length, 1 thread), rounds
#    alternating: evolve's own figure (generations.csv's `seconds`) against evaluate's wall
#    time, and the CPU seconds of each (evolve's less those of a 1-step run: its start-up),
#    which a busy machine disturbs less;
# 2. env.step's control steps per second for experiment A on one core (parallel_env on whole
#    3000-step trials, actions drawn beforehand), and the bare swarmsense.Trial.step's.
# A benchmark, not a test: it asserts nothing; the targets are evaluate within 5 % of evolve
# and env.step >= 20,000 steps/s.
#
#   scripts/bench-python.sh [BUILD_DIR] [ROUNDS]     (default build/release, 5)
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build/release}
ROUNDS=${2:-5}
[ -x "$BUILD/swarmsense" ] || { echo "bench-python: $BUILD/swarmsense: not built" >&2; exit 2; }
export PYTHONPATH=$BUILD/python PYTHONDONTWRITEBYTECODE=1
# one core: the first of this process's CPUs
PIN=()
if command -v taskset >/dev/null; then PIN=(taskset -c "$(taskset -pc $$ | sed 's/.*: //; s/[-,].*//')"); fi

"${PIN[@]}" /usr/bin/python3 - "$BUILD/swarmsense" "$ROOT/configs/foraging/dynamic.yaml" "$ROUNDS" <<'PY'
import csv, os, resource, statistics, subprocess, sys, tempfile, time
import numpy as np
import swarmsense

binary, config, rounds = sys.argv[1], sys.argv[2], int(sys.argv[3])
population, samples, steps = 20, 5, 3000
trials = population * samples


def evolve(trial_steps, out):
    """evolve generation 0 of the batch: (its own trials/s, its CPU seconds)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([binary, "evolve", config, "--population", str(population), "--generations", "1",
                    "--samples", str(samples), "--steps", str(trial_steps), "--threads", "1", "--out", out],
                   check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    with open(os.path.join(out, "generations.csv")) as f:
        row = next(csv.DictReader(f))
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    return int(row["evaluations"]) / float(row["seconds"]), cpu


print(f"batch: experiment A ({os.path.relpath(config)}), {population} genomes x {samples} samples x "
      f"{steps} steps, 1 thread")
exp = swarmsense.Experiment(config, overrides={"trial.steps": steps, "evolution.population": population,
                                               "evolution.samples": samples})
genomes = exp.initial_population()
walls, cpus = [], []
with tempfile.TemporaryDirectory() as tmp:
    for r in range(rounds):
        evolve_rate, evolve_cpu = evolve(steps, f"{tmp}/run_{r}")
        _, startup_cpu = evolve(1, f"{tmp}/startup_{r}")
        t0, c0 = time.perf_counter(), time.process_time()
        exp.evaluate(genomes, generation=0, threads=1)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        walls.append((evolve_rate, trials / wall))
        cpus.append(cpu / (evolve_cpu - startup_cpu))
        print(f"  round {r + 1}: evolve {evolve_rate:.2f} trials/s, exp.evaluate {trials / wall:.2f} trials/s; "
              f"CPU time evaluate / evolve {cpus[-1]:.3f}")
best_evolve, best_python = max(w[0] for w in walls), max(w[1] for w in walls)
print(f"best: evolve {best_evolve:.2f} trials/s, exp.evaluate {best_python:.2f} trials/s "
      f"({100 * (best_python / best_evolve - 1):+.1f} %); CPU time per trial, evaluate / evolve: "
      f"median {statistics.median(cpus):.3f}")

# env.step on experiment A: a whole trial of 3000 steps per round, actions drawn beforehand
exp = swarmsense.Experiment(config)
env = exp.parallel_env(seed=1)
agent, steps = env.possible_agents[0], exp.trial_steps
actions = np.random.default_rng(1).uniform(0, 1, (steps, len(env.action_names)))
rows = actions[:, None, :].copy()
env_rates, trial_rates = [], []
for r in range(rounds):
    env.reset()
    t0 = time.perf_counter()
    for t in range(steps):
        env.step({agent: actions[t]})
    env_rates.append(steps / (time.perf_counter() - t0))
    trial = swarmsense.Trial(exp, seed=1)
    t0 = time.perf_counter()
    for t in range(steps):
        trial.step(rows[t])
    trial_rates.append(steps / (time.perf_counter() - t0))
    print(f"  round {r + 1}: env.step {env_rates[-1]:,.0f} steps/s, Trial.step {trial_rates[-1]:,.0f} steps/s")
print(f"best: experiment A, one core: env.step {max(env_rates):,.0f} steps/s (median "
      f"{statistics.median(env_rates):,.0f}), swarmsense.Trial.step {max(trial_rates):,.0f} steps/s")
PY
