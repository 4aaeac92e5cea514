#!/usr/bin/env bash
# Instructions per control step of each benchmark scene, counted by valgrind's callgrind, which
# gives the same total for the same binary and inputs whatever else the machine does (issue 32):
#   scripts/bench-instructions.sh [BINARY]            (default build/release/swarmsense)
# Each scene is one evolved controller's trial replayed twice, at SHORT and LONG control steps
# (default 100 and 300); instructions per step = (I(LONG) - I(SHORT)) / (LONG - SHORT), which
# cancels start-up (loading, compiling the model) and keeps only stepping. Only the scenario's
# Step is counted (callgrind --toggle-collect): the replay's trace row of every step (about
# 17,000 instructions of number formatting, a third of experiment A's figure before this
# option) is not what an evaluation pays; TOTAL=1 counts the whole process as before. Scenes,
# kinematic:
#   a      experiment A (1 robot, 35 preys): results/experiment_a_powered/dynamic_h3/run_4
#   b20    experiment B, 20 predators + 10 preys (sample 8): the best collective run
#   b100   experiment B's scaled arena, 100 predators + 50 preys: the same genome
#   c      experiment C (10 robots): results/experiment_c_powered/collective/run_4
# Prints one line per scene: scene, steps, instructions per control step. SHORT, LONG and
# SCENES (e.g. SCENES="a b20") and TOTAL may be set in the environment.
# Debian 12's valgrind (3.19) cannot decode RDTSCP, which libhwy (linked through FFmpeg's
# libjxl) runs in its start-up code (hwy::platform::TimerResolution); a one-function library
# preloaded under valgrind answers that call instead. It touches no swarmsense code.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/release/swarmsense}
short=${SHORT:-100}
long=${LONG:-300}
scenes=${SCENES:-a b20 b100 c}
[ -x "$bin" ] || { echo "bench-instructions: $bin: not an executable" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "bench-instructions: valgrind is not installed" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# the preloaded stand-in for libhwy's timer probe (see above)
printf '#include <cstdint>\nnamespace hwy { namespace platform {\nuint64_t TimerResolution() { return 1; }\n} }\n' >"$tmp/hwy_timer.cc"
g++ -shared -fPIC -O2 -o "$tmp/hwy_timer.so" "$tmp/hwy_timer.cc"

# config RUN_OR_FILE STEPS OUT: a config of the scene at STEPS control steps
config() {
  /usr/bin/python3 -c 'import sys; sys.dont_write_bytecode = True
sys.path.insert(0, "scripts/replication")
from post_evaluate_runs import set_key
print(set_key(open(sys.argv[1]).read(), "trial.steps", sys.argv[2]), end="")' "$1" "$2" >"$3"
}

# only the scenario's Step, unless TOTAL=1
collect=(--toggle-collect='swarmsense::*Scenario::Step(swarmsense::Episode&) const')
[ "${TOTAL:-0}" = 1 ] && collect=()

# instructions RUN CONFIG SAMPLE: callgrind's total for one replay
instructions() {
  LD_PRELOAD=$tmp/hwy_timer.so valgrind --tool=callgrind --callgrind-out-file=/dev/null "${collect[@]}" \
    "$bin" replay "$1" --config "$2" --sample "$3" 2>"$tmp/vg.txt" >/dev/null ||
    { echo "bench-instructions: valgrind failed: $(grep -v '^==' "$tmp/vg.txt" | head -3)" >&2; exit 1; }
  awk '/Collected :/ {print $NF}' "$tmp/vg.txt"
}

printf "%-6s %8s %16s\n" scene steps instructions/step
for scene in $scenes; do
  case $scene in
    a) run=results/experiment_a_powered/dynamic_h3/run_4 base=$run/config.yaml sample=0 ;;
    b20) run=results/experiment_b_powered/collective/run_7 base=$run/config.yaml sample=8 ;;
    b100) run=results/experiment_b_powered/collective/run_7 base=configs/predator_prey/scaled.yaml sample=0 ;;
    c) run=results/experiment_c_powered/collective/run_4 base=$run/config.yaml sample=0 ;;
    *) echo "bench-instructions: unknown scene '$scene' (a, b20, b100, c)" >&2; exit 2 ;;
  esac
  config "$base" "$short" "$tmp/short.yaml"
  config "$base" "$long" "$tmp/long.yaml"
  i_short=$(instructions "$run" "$tmp/short.yaml" "$sample")
  i_long=$(instructions "$run" "$tmp/long.yaml" "$sample")
  printf "%-6s %8d %16d\n" "$scene" "$((long - short))" "$(((i_long - i_short) / (long - short)))"
done
