#!/usr/bin/env bash
# Issue 28's replication tools on a committed run (experiment A, dynamic_h3 run 4) at 60-step
# trials: post_evaluate_runs.py gives run 4 the master seed 10004 and the asked trial length,
# and its evaluation row 1 is what `replay --config ... --sample 1` reproduces; range_gap_runs.py
# gives the mean of range - closest_prey that awk computes from the replayed trace itself.
#
#   bash replication_tools_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u
. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
cd "$SRC" || fail "no source folder $SRC"
RUN=results/experiment_a_powered/dynamic_h3/run_4
export PYTHONDONTWRITEBYTECODE=1

# the variant config: seed 10000 + 4, 60 steps, nothing else changed
/usr/bin/python3 scripts/replication/post_evaluate_runs.py results/experiment_a_powered "$TMP/rep" \
  --setups dynamic_h3 --runs 4 --samples 2 --threads 1 --set trial.steps=60 --exe "$BIN" \
  >"$TMP/out.txt" 2>&1 || fail "post_evaluate_runs: $(tail -3 "$TMP/out.txt")"
CFG=$TMP/rep/dynamic_h3/run_4/config.yaml
grep -qx "seed: 10004" "$CFG" || fail "the config's seed is not 10004: $(grep '^seed' "$CFG")"
grep -qx "  steps: 60" "$CFG" || fail "the config's trial is not 60 steps"
[ "$(diff "$RUN/config.yaml" "$CFG" | grep -c '^>')" = 2 ] ||
  fail "more than the seed and the steps changed: $(diff "$RUN/config.yaml" "$CFG")"
rows=$(($(wc -l <"$TMP/rep/dynamic_h3/run_4/evaluation.csv") - 1))
[ "$rows" = 2 ] || fail "evaluation.csv has $rows samples, not 2"

# sample 1 again by replay: the same fitness to the last digit
want=$(awk -F, 'NR == 3 {print $3}' "$TMP/rep/dynamic_h3/run_4/evaluation.csv")
got=$("$BIN" replay "$RUN" --config "$CFG" --sample 1 --trace "$TMP/trace.csv" | awk '{print $4}')
[ -n "$want" ] && [ "$want" = "$got" ] || fail "replay sample 1 gave fitness '$got', evaluation.csv '$want'"

# the range gap of sample 1 alone (--samples 2 covers 0 and 1): awk from the traces themselves
/usr/bin/python3 report/range_gap_runs.py results/experiment_a_powered --replication "$TMP/rep" \
  --out "$TMP/gap.csv" --samples 2 --runs 4 --exe "$BIN" >"$TMP/out.txt" 2>&1 ||
  fail "range_gap_runs: $(tail -3 "$TMP/out.txt")"
"$BIN" replay "$RUN" --config "$CFG" --sample 0 --trace "$TMP/trace0.csv" >/dev/null
expected=$(awk -F, 'FNR == 1 {for (i = 1; i <= NF; i++) col[$i] = i; next}
                    {s += $col["range"] - $col["closest_prey"]; n++} END {printf "%.9f %d", s / n, n}' \
           "$TMP/trace0.csv" "$TMP/trace.csv")
actual=$(awk -F, 'NR == 2 {printf "%.9f %d", $5, $4}' "$TMP/gap.csv")
[ "$expected" = "$actual" ] || fail "gap and steps '$actual', awk from the traces '$expected'"
[ "${actual#* }" = 120 ] || fail "2 samples of 60 steps should give 120 rows, got ${actual#* }"

# a replication folder without the run's config is refused with a sentence, not a traceback
/usr/bin/python3 report/range_gap_runs.py results/experiment_a_powered --replication "$TMP/none" \
  --out "$TMP/gap2.csv" --runs 4 --exe "$BIN" >"$TMP/out.txt" 2>&1 && fail "a missing config was accepted"
grep -q "config.yaml: missing (post-evaluate the run" "$TMP/out.txt" || fail "unclear message: $(cat "$TMP/out.txt")"
echo "PASS replication_tools_test"
