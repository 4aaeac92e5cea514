#!/usr/bin/env bash
# kill -9 a CMA-ES and a MAP-Elites evolution (optimizers with a state beyond the population,
# issue 16) after >= 2 generations and resume it: the result must be the files of an
# uninterrupted run (generations.csv without `seconds`, genomes/, best.txt, archive.csv, and
# the checkpoint from its population on: the optimizer's state included).
#
#   bash kill_resume_optimizers_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
GENERATIONS=6

# the checkpoint from "population " to its checksum line (the history has wall-clock seconds)
state_of() { sed -n '/^population /,/^checksum /p' "$1/checkpoint.txt" | grep -v '^checksum '; }

for algorithm in cmaes map_elites; do
  flags=(--algorithm "$algorithm" --population 20 --generations "$GENERATIONS" --samples 2
         --steps 1500 --threads 2)
  killed=$TMP/killed_$algorithm reference=$TMP/reference_$algorithm
  "$BIN" evolve "$CONFIG" "${flags[@]}" --out "$killed" >"$TMP/start.log" 2>&1 &
  PID=$!
  wait_for 120 "2 generations of $algorithm" has_generations "$killed" 2
  kill9 "$algorithm's evolve"
  n=$(generations_done "$killed")
  [ "$n" -lt "$GENERATIONS" ] || fail "$algorithm: finished before kill -9 (make it bigger)"
  echo "$algorithm: killed with $n of $GENERATIONS generations done"
  "$BIN" evolve --resume "$killed" >"$TMP/resume.log" 2>&1 || fail "$algorithm: resume: $(tail -3 "$TMP/resume.log")"
  "$BIN" evolve "$CONFIG" "${flags[@]}" --out "$reference" >/dev/null 2>&1 || fail "$algorithm: reference run"
  cmp -s <(cut -d, -f1-7 "$killed/generations.csv") <(cut -d, -f1-7 "$reference/generations.csv") ||
    fail "$algorithm: generations.csv differs"
  diff -r "$killed/genomes" "$reference/genomes" >/dev/null || fail "$algorithm: genomes/ differ"
  cmp -s "$killed/best.txt" "$reference/best.txt" || fail "$algorithm: best.txt differs"
  cmp -s <(state_of "$killed") <(state_of "$reference") || fail "$algorithm: checkpoint state differs"
  grep -q '^optimizer_state ' "$killed/checkpoint.txt" || fail "$algorithm: no optimizer state"
  if [ "$algorithm" = map_elites ]; then
    cmp -s "$killed/archive.csv" "$reference/archive.csv" || fail "map_elites: archive.csv differs"
  fi
done
echo "kill_resume_optimizers_test: ok"
