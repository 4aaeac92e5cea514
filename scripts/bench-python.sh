#!/usr/bin/env bash
# The Python module's speed against the command line's (docs/python.md, docs/performance.md):
# 1. exp.evaluate's trials per second against `swarmsense evolve`'s on the same batch
#    (generation 0 of the same population, samples and trial length, 1 thread; evolve's own
#    figure from generations.csv's `seconds`), rounds alternating, the best of each;
# 2. env.step's control steps per second for experiment A on one core (parallel_env on whole
#    3000-step trials, actions drawn beforehand), and the bare swarmsense.Trial.step's.
# A benchmark, not a test: it asserts nothing; the targets are evaluate within 5 % of evolve
# and env.step >= 20,000 steps/s.
#
#   scripts/bench-python.sh [BUILD_DIR] [ROUNDS]     (default build/release, 3)
set -euo pipefail

ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${1:-$ROOT/build/release}
ROUNDS=${2:-3}
CONFIG=$ROOT/configs/foraging/dynamic.yaml
POPULATION=20 SAMPLES=5 STEPS=3000
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
export PYTHONPATH=$BUILD/python
# one core: the first of this process's CPUs
PIN=()
if command -v taskset >/dev/null; then PIN=(taskset -c "$(taskset -pc $$ | sed 's/.*: //; s/[-,].*//')"); fi

echo "batch: experiment A (configs/foraging/dynamic.yaml), $POPULATION genomes x $SAMPLES samples x $STEPS steps, 1 thread"
best_evolve=0 best_python=0
for r in $(seq "$ROUNDS"); do
  "${PIN[@]}" "$BUILD/swarmsense" evolve "$CONFIG" --population $POPULATION --generations 1 --samples $SAMPLES \
    --steps $STEPS --threads 1 --out "$TMP/run_$r" >/dev/null
  evolve=$(awk -F, 'NR == 2 { printf "%.2f", $6 / $8 }' "$TMP/run_$r/generations.csv")
  python=$("${PIN[@]}" /usr/bin/python3 - "$CONFIG" $POPULATION $SAMPLES $STEPS <<'PY'
import sys, time
import swarmsense
config, population, samples, steps = sys.argv[1], *map(int, sys.argv[2:5])
exp = swarmsense.Experiment(config, overrides={"trial.steps": steps, "evolution.population": population,
                                               "evolution.samples": samples})
genomes = exp.initial_population()
t0 = time.perf_counter()
exp.evaluate(genomes, generation=0, threads=1)
print(f"{population * samples / (time.perf_counter() - t0):.2f}")
PY
)
  echo "  round $r: evolve $evolve trials/s, exp.evaluate $python trials/s"
  best_evolve=$(awk -v a="$best_evolve" -v b="$evolve" 'BEGIN { print (b > a ? b : a) }')
  best_python=$(awk -v a="$best_python" -v b="$python" 'BEGIN { print (b > a ? b : a) }')
done
awk -v e="$best_evolve" -v p="$best_python" \
  'BEGIN { printf "best: evolve %.2f trials/s, exp.evaluate %.2f trials/s (%+.1f %%)\n", e, p, 100 * (p / e - 1) }'

"${PIN[@]}" /usr/bin/python3 - "$CONFIG" "$ROUNDS" <<'PY'
import sys, time
import numpy as np
import swarmsense
config, rounds = sys.argv[1], int(sys.argv[2])
exp = swarmsense.Experiment(config)
env = exp.parallel_env(seed=1)
agent, steps = env.possible_agents[0], exp.trial_steps
actions = np.random.default_rng(1).uniform(0, 1, (steps, len(env.action_names)))
rows = actions[:, None, :].copy()
best_env = best_trial = 0.0
for r in range(rounds):
    env.reset()
    t0 = time.perf_counter()
    for t in range(steps):
        env.step({agent: actions[t]})
    env_rate = steps / (time.perf_counter() - t0)
    trial = swarmsense.Trial(exp, seed=1)
    t0 = time.perf_counter()
    for t in range(steps):
        trial.step(rows[t])
    trial_rate = steps / (time.perf_counter() - t0)
    print(f"  round {r + 1}: env.step {env_rate:,.0f} steps/s, Trial.step {trial_rate:,.0f} steps/s")
    best_env, best_trial = max(best_env, env_rate), max(best_trial, trial_rate)
print(f"best: experiment A, one core: env.step {best_env:,.0f} steps/s, swarmsense.Trial.step {best_trial:,.0f} steps/s")
PY
