#!/usr/bin/env bash
# Optimizer benchmark (issue 16): every algorithm at the same evaluation budget, SEEDS seeds
# each, on experiment A (foraging, dynamic sensors) and experiment B (predator_prey,
# collective sensors; descriptor: dispersion x distance to the closest prey). After a
# run, each generation k * EVERY (and the last) contributes the run's best genome so far (the
# generation genome with the highest fitness in evolution up to then), post-evaluated on POST
# fresh samples per condition (`swarmsense evaluate --genome`). The plot: median over seeds
# (band: quartiles) of that post-evaluated fitness against the evaluations (trials) used.
#
#   scripts/optimizer-benchmark.sh [OUT_DIR]        (default runs/optimizer-benchmark)
# Scale (environment): SEEDS=10 POPULATION=20 GENERATIONS=20 SAMPLES_A=3 STEPS_A=1000
#   POPULATION_B=20 GENERATIONS_B=15 SAMPLES_B=9 STEPS_B=1000 POST=10 EVERY=5 THREADS=0
# (1,200 trials per run of A, 2,700 per run of B; on the 2-core machine, beside a build, a run
# of A took ~3 s and one of B ~65 s with its post-evaluations: about 70 minutes in all)
#   A_ALGORITHMS="ga cmaes sep_cmaes openai_es map_elites novelty"
#   B_ALGORITHMS="ga cmaes sep_cmaes openai_es map_elites novelty"  BIN=build/release/swarmsense
# Every algorithm gets the same population, so the same evaluations per generation. A killed
# benchmark continues where it stopped when started again (runs resume, finished
# post-evaluations are kept). Writes OUT_DIR/{a,b}/ALGORITHM/seedN/ (run folders, post/),
# OUT_DIR/benchmark.csv and OUT_DIR/benchmark.png.
set -euo pipefail

OUT=${1:-runs/optimizer-benchmark}
BIN=${BIN:-build/release/swarmsense}
SEEDS=${SEEDS:-10}
POST=${POST:-10}
EVERY=${EVERY:-5}
THREADS=${THREADS:-0}
A_ALGORITHMS=${A_ALGORITHMS-"ga cmaes sep_cmaes openai_es map_elites novelty"}
B_ALGORITHMS=${B_ALGORITHMS-"ga cmaes sep_cmaes openai_es map_elites novelty"}  # empty: A only
trap 'echo "optimizer-benchmark: a command failed (line $LINENO)" >&2' ERR

# evolve (or resume) one run, then post-evaluate its best-so-far genomes
one_run() {
  local config=$1 algorithm=$2 seed=$3 population=$4 generations=$5 samples=$6 steps=$7 run=$8
  if [[ -f "$run/checkpoint.txt" ]]; then
    "$BIN" evolve --resume "$run" --threads "$THREADS" >/dev/null
  else
    rm -rf "$run"
    "$BIN" evolve "$config" --algorithm "$algorithm" --seed "$seed" --population "$population" \
      --generations "$generations" --samples "$samples" --steps "$steps" --threads "$THREADS" \
      --out "$run" >/dev/null
  fi
  mkdir -p "$run/post"
  # the generations k * EVERY - 1 and the last; at each, the best generation so far
  awk -F, -v every="$EVERY" -v last="$generations" '
    NR > 1 { g = $1; if (best == "" || $2 > best) { best = $2; at = g }
             if ((g + 1) % every == 0 || g + 1 == last) print g, at }' "$run/generations.csv" |
  while read -r generation best_at; do
    local genome; genome=$(printf '%s/genomes/gen_%06d.txt' "$run" "$best_at")
    local post; post=$(printf '%s/post/gen_%06d.csv' "$run" "$best_at")
    [[ -f "$post" ]] || "$BIN" evaluate "$run" --genome "$genome" --samples "$POST" \
                          --threads "$THREADS" --out "$post" >/dev/null
  done
}

# every algorithm and seed of one experiment
experiment() {
  local name=$1 config=$2 algorithms=$3 population=$4 generations=$5 samples=$6 steps=$7
  for algorithm in $algorithms; do
    for seed in $(seq 1 "$SEEDS"); do
      echo "$(date -u +%H:%M:%S) $name $algorithm seed $seed"
      one_run "$config" "$algorithm" "$seed" "$population" "$generations" "$samples" "$steps" \
        "$OUT/$name/$algorithm/seed$seed"
    done
  done
}

start=$(date +%s)
experiment a configs/foraging/dynamic.yaml "$A_ALGORITHMS" "${POPULATION:-20}" \
  "${GENERATIONS:-20}" "${SAMPLES_A:-3}" "${STEPS_A:-1000}"
[[ -z "$B_ALGORITHMS" ]] || experiment b configs/predator_prey/collective.yaml "$B_ALGORITHMS" \
  "${POPULATION_B:-20}" "${GENERATIONS_B:-15}" "${SAMPLES_B:-9}" "${STEPS_B:-1000}"
"${SWARMSENSE_PYTHON:-/usr/bin/python3}" "$(dirname "$0")/optimizer_benchmark_plot.py" "$OUT" "$EVERY"
echo "optimizer-benchmark: $(( $(date +%s) - start )) s; $OUT/benchmark.csv, $OUT/benchmark.png"
