#!/usr/bin/env bash
# evaluate --faults and robustness on a tiny predator-prey run: the faults file's CSV, the
# sweep's CSV and figure, the sweep's level 0 equal to evaluate without faults (a faults
# section of zeros changes nothing), the same CSV with 1 and 2 threads, replay of a faulty
# sample equal to its evaluate row.
#
#   bash robustness_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
# experiment B with 4 m eyes, so that predators see preys (and faults matter) in 300 steps
CONFIG=$TMP/collective.yaml
sed 's/eyes: {range: 0.8,/eyes: {range: 4,/' "$SRC/configs/predator_prey/collective.yaml" >"$CONFIG"
grep -q 'eyes: {range: 4,' "$CONFIG" || fail "no eyes line to edit"

RUN=$TMP/run
"$BIN" evolve "$CONFIG" --population 6 --generations 2 --samples 1 --steps 300 --threads 2 \
  --out "$RUN" >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?: $(cat "$TMP/evolve.log")"

# --- evaluate --faults: its own CSV, beside evaluation.csv ---------------------------------------
"$BIN" evaluate "$RUN" --samples 1 >"$TMP/plain.log" 2>&1 || fail "evaluate: $(cat "$TMP/plain.log")"
"$BIN" evaluate "$RUN" --samples 1 --faults "$SRC/configs/faults/example.yaml" >"$TMP/faulty.log" 2>&1 ||
  fail "evaluate --faults: $(cat "$TMP/faulty.log")"
[ -f "$RUN/evaluation_faults_example.csv" ] || fail "no evaluation_faults_example.csv"
cmp -s "$RUN/evaluation.csv" "$RUN/evaluation_faults_example.csv" && fail "faults changed nothing"
# replay of faulty sample 4 (10 robots, 5 preys) prints the fitness of its evaluate row
want=$(awk -F, 'NR == 6 {print $3}' "$RUN/evaluation_faults_example.csv")
"$BIN" replay "$RUN" --sample 4 --faults "$SRC/configs/faults/example.yaml" >"$TMP/replay.log" 2>&1 ||
  fail "replay --faults: $(cat "$TMP/replay.log")"
grep -q "fitness $want " "$TMP/replay.log" || fail "replay gave $(cat "$TMP/replay.log"), evaluate $want"

# --- robustness: CSV, figure, level 0 = no faults, threads do not matter ------------------------
for t in 1 2; do
  "$BIN" robustness "$RUN" --sweep communication.loss=0,0.5,1 --samples 1 --threads $t -o "$TMP/r$t" \
    >"$TMP/robust$t.log" 2>&1 || fail "robustness --threads $t: $(cat "$TMP/robust$t.log")"
done
CSV=$TMP/r1/robustness_communication.loss.csv
[ "$(head -1 "$CSV")" = "key,level,samples,failed,mean,sd,median,drop_percent,u,p,effect" ] || fail "header $(head -1 "$CSV")"
[ "$(wc -l <"$CSV")" -eq 4 ] || fail "$CSV: $(wc -l <"$CSV") lines, expected 4"
cmp -s "$CSV" "$TMP/r2/robustness_communication.loss.csv" || fail "1 and 2 threads differ"
for ext in png svg; do [ -s "$TMP/r1/robustness_communication.loss.$ext" ] || fail "no .$ext figure"; done
# level 0's mean is evaluate's mean (9 samples, one per combination, the same seeds)
level0=$(awk -F, 'NR == 2 {print $5}' "$CSV")
plain=$(awk -F, 'NR > 1 {s += $3; n++} END {printf "%.12g", s / n}' "$RUN/evaluation.csv")
[ "$(printf '%.12g' "$level0")" = "$plain" ] || fail "level 0 mean $level0, evaluate mean $plain"
grep -q '^communication.loss,0,9,0,' "$CSV" || fail "level 0 row: $(sed -n 2p "$CSV")"
echo "PASS robustness_test"
