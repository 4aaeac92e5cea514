#!/usr/bin/env bash
# Wall-clock throughput of two binaries in one interleaved run (issue 32): one thread,
# kinematic, each scene's `bench` run alternately with OLD and NEW, ROUNDS times each:
#   scripts/bench-compare.sh OLD NEW [ROUNDS]        (default 3 rounds, 3 s a measurement)
# Scenes (SCENES may pick some, e.g. SCENES="b20 evo"):
#   a     experiment A (1 robot, 35 preys): results/experiment_a_powered/dynamic_h3/run_4
#   b20   experiment B, 20 predators + 10 preys: results/experiment_b_powered/collective/run_7
#   b100  experiment B scaled, 100 + 50: configs/predator_prey/scaled.yaml
#   evo   experiment B evolution-shaped (`--evolution on`: 9 conditions, 5 to 20 robots)
# Prints per scene the best swarmsense control steps/s of each binary and NEW / OLD. Run it on
# a machine as quiet as can be had; the two binaries share whatever else runs.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { echo "usage: scripts/bench-compare.sh OLD NEW [ROUNDS]" >&2; exit 2; }
old=$1 new=$2 rounds=${3:-3}
for bin in "$old" "$new"; do
  [ -x "$bin" ] || { echo "bench-compare: $bin: not an executable" >&2; exit 2; }
done
[[ $rounds =~ ^[1-9][0-9]*$ ]] || { echo "bench-compare: ROUNDS must be a positive integer, got '$rounds'" >&2; exit 2; }
scenes=${SCENES:-a b20 b100 evo}

# steps BINARY SCENE: one measurement, control steps per second
steps() {
  local out
  case $2 in
    a) out=$("$1" bench results/experiment_a_powered/dynamic_h3/run_4/config.yaml --seconds 3 --threads 1 --fidelity kinematic) ;;
    b20) out=$("$1" bench results/experiment_b_powered/collective/run_7/config.yaml --seconds 3 --threads 1 --fidelity kinematic) ;;
    b100) out=$("$1" bench configs/predator_prey/scaled.yaml --seconds 3 --threads 1 --fidelity kinematic) ;;
    evo) out=$("$1" bench results/experiment_b_powered/collective/run_7/config.yaml --seconds 1 --threads 1 --fidelity kinematic --evolution on) ;;
    *) echo "bench-compare: unknown scene '$2' (a, b20, b100, evo)" >&2; exit 2 ;;
  esac
  if [ "$2" = evo ]; then
    # the evolution-shaped table's row: fidelity, trials, 1 thread steps/s, ...
    awk '/^evolution-shaped/ {e = 1} e && $1 == "kinematic" {print $3}' <<<"$out"
  else
    # the one-genome row: the two figures before the overhead's percent
    awk '$1 == "kinematic" {for (i = 1; i <= NF; ++i) if ($i ~ /%$/) {print $(i - 1); exit}}' <<<"$out"
  fi
}

printf "%-6s %12s %12s %8s\n" scene old/s new/s new/old
for scene in $scenes; do
  best_old=0 best_new=0
  for ((r = 0; r < rounds; ++r)); do
    o=$(steps "$old" "$scene"); n=$(steps "$new" "$scene")
    best_old=$(awk -v a="$best_old" -v b="$o" 'BEGIN {print (b > a ? b : a)}')
    best_new=$(awk -v a="$best_new" -v b="$n" 'BEGIN {print (b > a ? b : a)}')
  done
  awk -v s="$scene" -v o="$best_old" -v n="$best_new" 'BEGIN {printf "%-6s %12.0f %12.0f %7.3fx\n", s, o, n, n / o}'
done
