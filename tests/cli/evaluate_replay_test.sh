#!/usr/bin/env bash
# evaluate and replay on a tiny run: the CSV, its summary, the per-step trace, and that
# `replay --sample K` reproduces row K of evaluation.csv exactly.
#
#   bash evaluate_replay_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
STEPS=200

RUN=$TMP/run
"$BIN" evolve "$CONFIG" --population 10 --generations 2 --samples 2 --steps "$STEPS" \
  --threads 2 --out "$RUN" >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?: $(cat "$TMP/evolve.log")"

# --- evaluate ---------------------------------------------------------------------------------
"$BIN" evaluate "$RUN" --samples 5 >"$TMP/evaluate.log" 2>&1 ||
  fail "evaluate exited with $?: $(cat "$TMP/evaluate.log")"
CSV=$RUN/evaluation.csv
SUMMARY=$RUN/evaluation_summary.yaml
[ -f "$CSV" ] || fail "no $CSV"
[ -f "$SUMMARY" ] || fail "no $SUMMARY"
HEADER="sample,seed,fitness,preys,bootstrap,collision_penalty,collision_steps,mean_range,mean_opening_deg,failed"
[ "$(head -n 1 "$CSV")" = "$HEADER" ] || fail "evaluation.csv header is '$(head -n 1 "$CSV")'"
[ "$(wc -l <"$CSV")" -eq 6 ] || fail "evaluation.csv has $(wc -l <"$CSV") lines, not 1 + 5"
# rows: samples 0..4 in order, 10 fields, numeric fitness, distinct seeds, not failed
awk -F, 'NR > 1 {
  if (NF != 10) { print "row " NR - 1 " has " NF " fields"; exit 1 }
  if ($1 != NR - 2) { print "row " NR - 1 " is sample " $1; exit 1 }
  if ($3 !~ /^-?[0-9.]+(e-?[0-9]+)?$/) { print "fitness not a number: " $3; exit 1 }
  if ($10 != 0) { print "sample " $1 " failed"; exit 1 }
  if (seen[$2]++) { print "seed " $2 " used twice"; exit 1 }
}' "$CSV" >"$TMP/rows.err" || fail "evaluation.csv: $(cat "$TMP/rows.err")"

grep -qx 'samples: 5' "$SUMMARY" || fail "summary lacks 'samples: 5': $(cat "$SUMMARY")"
grep -qx 'failed: 0' "$SUMMARY" || fail "summary lacks 'failed: 0'"
FIT_LINE=$(grep '^fitness: {mean: ' "$SUMMARY") || fail "summary lacks the fitness line"
field() { sed -n "s/.*[{ ]$1: \([^,}]*\).*/\1/p" <<<"$FIT_LINE"; }
MEAN=$(field mean)
SD=$(field sd)
MEDIAN=$(field median)
[ -n "$MEAN" ] && [ -n "$SD" ] && [ -n "$MEDIAN" ] || fail "fitness line lacks mean/sd/median: $FIT_LINE"
for term in preys bootstrap collision_penalty collision_steps mean_range mean_opening_deg; do
  grep -q "^$term: {mean: .*, sd: .*, median: .*, min: .*, max: .*}$" "$SUMMARY" ||
    fail "summary lacks the statistics of $term"
done
# the terminal shows the summary with 6 significant digits (printf %.6g of the file's numbers)
SHOWN=$(grep '^fitness: {mean: ' "$TMP/evaluate.log") || fail "evaluate did not print the fitness line"
WANT=$(printf 'fitness: {mean: %.6g, sd: %.6g, median: %.6g, min: %.6g, max: %.6g}' $MEAN $SD $MEDIAN \
  "$(field min)" "$(field max)")
[ "$SHOWN" = "$WANT" ] || fail "evaluate printed '$SHOWN', not '$WANT'"
# median (5 samples: the 3rd smallest) is the CSV's text; mean and sd agree with the rows
SORTED_3=$(tail -n +2 "$CSV" | cut -d, -f3 | sort -g | sed -n 3p)
[ "$MEDIAN" = "$SORTED_3" ] || fail "summary median $MEDIAN is not the middle fitness $SORTED_3"
awk -F, -v mean="$MEAN" -v sd="$SD" 'NR > 1 { x[NR] = $3; s += $3; n++ }
  END {
    m = s / n; for (i in x) q += (x[i] - m) ^ 2; d = sqrt(q / (n - 1));
    tol = 1e-9 * (1 + (m < 0 ? -m : m));
    if ((m - mean) ^ 2 > tol ^ 2) { print "mean " mean " vs rows " m; exit 1 }
    if ((d - sd) ^ 2 > tol ^ 2) { print "sd " sd " vs rows " d; exit 1 }
  }' "$CSV" >"$TMP/stats.err" || fail "summary statistics: $(cat "$TMP/stats.err")"

# the same evaluation again, and with other thread counts: the same bytes
cp "$CSV" "$TMP/first.csv"
cp "$SUMMARY" "$TMP/first_summary.yaml"
for threads in "" 1 2; do
  "$BIN" evaluate "$RUN" --samples 5 ${threads:+--threads "$threads"} >/dev/null 2>"$TMP/err" ||
    fail "evaluate --threads '$threads' exited with $?: $(cat "$TMP/err")"
  cmp -s "$CSV" "$TMP/first.csv" || fail "evaluation.csv changed on re-evaluation (threads '$threads')"
  cmp -s "$SUMMARY" "$TMP/first_summary.yaml" || fail "summary changed (threads '$threads')"
done
# --out elsewhere: same table, summary beside it
"$BIN" evaluate "$RUN" --samples 5 --out "$TMP/other.csv" >/dev/null 2>&1 || fail "evaluate --out exited with $?"
cmp -s "$TMP/other.csv" "$TMP/first.csv" || fail "evaluate --out wrote another table"
[ -f "$TMP/other_summary.yaml" ] || fail "evaluate --out wrote no other_summary.yaml"
# the first rows do not depend on how many samples there are
"$BIN" evaluate "$RUN" --samples 3 --out "$TMP/three.csv" >/dev/null 2>&1 || fail "evaluate --samples 3 exited with $?"
[ "$(cat "$TMP/three.csv")" = "$(head -n 4 "$TMP/first.csv")" ] ||
  fail "--samples 3 rows differ from the first 3 rows of --samples 5"

# --- replay -----------------------------------------------------------------------------------
ROW3=$(awk -F, '$1 == "3"' "$CSV")
SEED3=$(cut -d, -f2 <<<"$ROW3")
FITNESS3=$(cut -d, -f3 <<<"$ROW3")
TRACE=$TMP/T.csv
"$BIN" replay "$RUN" --sample 3 --trace "$TRACE" >"$TMP/replay.log" 2>&1 ||
  fail "replay exited with $?: $(cat "$TMP/replay.log")"
REPLAY_FITNESS=$(sed -n 's/.*  fitness \([^ ]*\).*/\1/p' "$TMP/replay.log" | head -n 1)
REPLAY_SEED=$(sed -n 's/^seed \([0-9]*\) .*/\1/p' "$TMP/replay.log" | head -n 1)
[ "$REPLAY_FITNESS" = "$FITNESS3" ] ||
  fail "replay --sample 3 fitness '$REPLAY_FITNESS' is not row 3's '$FITNESS3'"
[ "$REPLAY_SEED" = "$SEED3" ] || fail "replay --sample 3 seed '$REPLAY_SEED' is not row 3's '$SEED3'"
grep -q FAILED "$TMP/replay.log" && fail "replay reports a failed trial"

[ -f "$TRACE" ] || fail "no trace written"
[ "$(wc -l <"$TRACE")" -eq $((STEPS + 1)) ] ||
  fail "trace has $(wc -l <"$TRACE") lines, not $STEPS steps + header"
TRACE_HEADER=$(head -n 1 "$TRACE")
case "$TRACE_HEADER" in
  step,time,x,y,heading,wheel_left,wheel_right,actuator,range,opening_deg,closest_prey*) ;;
  *) fail "trace header is '$TRACE_HEADER'" ;;
esac
COLUMNS=$(awk -F, 'NR == 1 { print NF }' "$TRACE")
awk -F, -v cols="$COLUMNS" 'NR > 1 {
  if (NF != cols) { print "row " NR - 1 " has " NF " fields, header " cols; exit 1 }
  if (NR > 2 && $1 != prev + 1) { print "step " $1 " after " prev; exit 1 }
  if (NR > 2 && $2 <= prevt) { print "time " $2 " after " prevt; exit 1 }
  for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) { print "not a number: " $i; exit 1 }
  prev = $1; prevt = $2
}' "$TRACE" >"$TMP/trace.err" || fail "trace: $(cat "$TMP/trace.err")"
LAST_STEP=$(tail -n 1 "$TRACE" | cut -d, -f1)
FIRST_STEP=$(sed -n 2p "$TRACE" | cut -d, -f1)
[ $((LAST_STEP - FIRST_STEP + 1)) -eq "$STEPS" ] || fail "trace steps $FIRST_STEP..$LAST_STEP"

# replaying again gives the same trace; --seed S is --sample K's seed
"$BIN" replay "$RUN" --sample 3 --trace "$TMP/T2.csv" >/dev/null 2>&1 || fail "second replay exited with $?"
cmp -s "$TRACE" "$TMP/T2.csv" || fail "a second replay wrote another trace"
"$BIN" replay "$RUN" --seed "$SEED3" >"$TMP/seed.log" 2>&1 || fail "replay --seed exited with $?"
[ "$(head -n 1 "$TMP/seed.log")" = "$(head -n 1 "$TMP/replay.log")" ] ||
  fail "replay --seed $SEED3 differs from --sample 3"
# another sample is another trial
"$BIN" replay "$RUN" --sample 0 >"$TMP/replay0.log" 2>&1 || fail "replay --sample 0 exited with $?"
[ "$(sed -n 's/.*  fitness \([^ ]*\).*/\1/p' "$TMP/replay0.log")" = "$(awk -F, '$1 == "0" { print $3 }' "$CSV")" ] ||
  fail "replay --sample 0 is not row 0"

# --- evaluate --config: the other config's trials (dynamic.yaml: 3,000 steps, not the run's
# 200), recorded in evaluation_<stem>_summary.yaml for the report --------------------------------
"$BIN" evaluate "$RUN" --config "$CONFIG" --samples 2 >"$TMP/other.log" 2>&1 ||
  fail "evaluate --config exited with $?: $(cat "$TMP/other.log")"
OTHER=$RUN/evaluation_dynamic_summary.yaml
[ "$(wc -l <"$RUN/evaluation_dynamic.csv")" -eq 3 ] || fail "evaluation_dynamic.csv is not 1 + 2 lines"
grep -qx "config: \"$CONFIG\"" "$OTHER" || fail "$OTHER does not name the config: $(head -3 "$OTHER")"
grep -qx "trial_steps: 3000" "$OTHER" || fail "$OTHER does not record 3000 trial steps: $(head -3 "$OTHER")"
grep -q "^trial_steps" "$SUMMARY" && fail "evaluation_summary.yaml (no --config) records trial_steps"

echo "PASS evaluate_replay_test"
