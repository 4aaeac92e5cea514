#!/usr/bin/env bash
# The CI campaign (configs/campaigns/ci_tiny.yaml: 2 setups x 2 runs x 3 generations) end to
# end: every run, index file, trace and video; its report holds every table and figure; a
# campaign killed (kill -9) twice and re-run ends with the same files and the same report
# tables as an uninterrupted one; re-running a finished campaign changes nothing; another
# campaign into the same folder is refused.
#
#   bash campaign_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
SETUPS=(dynamic fixed)
RUNS=2

# ci_tiny with 1,000-step trials: a generation takes long enough (about 60 ms) for the kills
# below to land inside a run, however fast the kinematic fidelity gets
CAMPAIGN=$TMP/ci_tiny_1000.yaml
sed 's/trial.steps: 200$/trial.steps: 1000/' "$SRC/configs/campaigns/ci_tiny.yaml" >"$CAMPAIGN"
on_fail() { show_tails 20 "$TMP"/*.log; }

# --- 1. the uninterrupted campaign ------------------------------------------------------------
REF=$TMP/reference
"$BIN" campaign "$CAMPAIGN" --threads 2 --out "$REF" >"$TMP/reference.log" 2>&1 ||
  fail "campaign exited with $?"
for s in "${SETUPS[@]}"; do
  for k in $(seq 1 $RUNS); do
    for f in config.yaml generations.csv best.txt checkpoint.txt evaluation.csv evaluation_summary.yaml; do
      [ -s "$REF/$s/run_$k/$f" ] || fail "no $s/run_$k/$f"
    done
    [ "$(wc -l <"$REF/$s/run_$k/generations.csv")" -eq 4 ] || fail "$s/run_$k has not 3 generations"
    [ "$(wc -l <"$REF/$s/run_$k/evaluation.csv")" -eq 6 ] || fail "$s/run_$k: not 5 post-evaluation samples"
  done
  [ -s "$REF/$s/best_trace.csv" ] || fail "no $s/best_trace.csv"
  head -n 1 "$REF/$s/best_trace.csv" | grep -q ',range,opening_deg,closest_prey,' ||
    fail "$s/best_trace.csv lacks range and closest_prey"
  [ -s "$REF/$s/best.mp4" ] || fail "no $s/best.mp4"
  [ -s "$REF/$s/best.h5" ] || fail "no $s/best.h5 (the best run recorded in full)"
  grep -q 'id="d-robots-x"' "$REF/$s/best.html" || fail "no $s/best.html with the trial's data"
done
[ "$(head -n 1 "$REF/runs.csv")" = "setup,run,seed,scenario,variant,hidden,genes,generations,best_generation,best_fitness,samples,failed,mean,sd,median,min,max,run_dir,seconds" ] ||
  fail "runs.csv header is $(head -n 1 "$REF/runs.csv")"
[ "$(wc -l <"$REF/runs.csv")" -eq 5 ] || fail "runs.csv has not 4 runs"
[ "$(wc -l <"$REF/setups.csv")" -eq 3 ] || fail "setups.csv has not 2 setups"
# run k evolves with seed k (seed: 1), whatever the setup
awk -F, 'NR > 1 && $3 != $2 { bad = 1 } END { exit bad }' "$REF/runs.csv" || fail "run seeds are not 1, 2"

# --- 2. its report: every table and figure ------------------------------------------------------
"$BIN" report "$REF" >"$TMP/report.log" 2>&1 || fail "report exited with $?"
REPORT=$REF/report
for t in performance mann_whitney sensor_range; do
  [ -s "$REPORT/$t.csv" ] && [ -s "$REPORT/$t.md" ] || fail "no table $t (.csv, .md)"
  grep -q "$t.csv" "$REPORT/index.html" || fail "index.html lacks table $t"
done
grep -q '^dynamic,foraging,dynamic,3,59,2,' "$REPORT/performance.csv" || fail "performance.csv lacks dynamic"
grep -q ',25.06,2.27,25.0,2.29,ch. 3.3.1$' "$REPORT/performance.csv" || fail "performance.csv lacks the thesis' dynamic values"
grep -q '^dynamic,fixed,runs,2,2,' "$REPORT/mann_whitney.csv" || fail "mann_whitney.csv lacks dynamic vs fixed"
for f in fitness_boxplots fitness_trajectories sensor_range genome_complexity; do
  for ext in png svg; do [ -s "$REPORT/figures/$f.$ext" ] || fail "no figure $f.$ext"; done
  grep -q "figures/$f.png" "$REPORT/index.html" || fail "index.html lacks figure $f"
done
for s in "${SETUPS[@]}"; do
  grep -q "src=\"../$s/best.mp4\"" "$REPORT/index.html" || fail "index.html lacks the video of $s"
done

# --- 3. kill -9 twice (mid-evolution, then while tracing and rendering), re-run to the end ------
KILLED=$TMP/killed
# Waits until FILE exists while PID runs, then kill -9s it.
kill_when() {
  wait_for 60 "$1" test -e "$1"
  kill9 "the campaign"
}
"$BIN" campaign "$CAMPAIGN" --threads 2 --out "$KILLED" >"$TMP/killed1.log" 2>&1 &
PID=$!
kill_when "$KILLED/dynamic/run_2/genomes/gen_000000.txt"
[ -e "$KILLED/runs.csv" ] && fail "the first kill came too late (runs.csv exists)"
"$BIN" campaign "$CAMPAIGN" --threads 1 --out "$KILLED" >"$TMP/killed2.log" 2>&1 &
PID=$!
kill_when "$KILLED/dynamic/best_trace.csv"
[ -e "$KILLED/runs.csv" ] && fail "the second kill came too late (runs.csv exists)"
"$BIN" campaign "$CAMPAIGN" --threads 2 --out "$KILLED" >"$TMP/killed3.log" 2>&1 ||
  fail "the final re-run exited with $?"
grep -q 'resuming at generation' "$TMP/killed2.log" "$TMP/killed3.log" ||
  fail "no run was resumed from its checkpoint"

# same files as the uninterrupted campaign (the seconds column and log.txt aside)
cut -d, -f1-18 "$REF/runs.csv" >"$TMP/ref_runs.csv"
cut -d, -f1-18 "$KILLED/runs.csv" >"$TMP/killed_runs.csv"
diff "$TMP/ref_runs.csv" "$TMP/killed_runs.csv" >/dev/null || fail "runs.csv differs: $(diff "$TMP/ref_runs.csv" "$TMP/killed_runs.csv")"
for f in campaign.yaml setups.csv; do cmp -s "$REF/$f" "$KILLED/$f" || fail "$f differs"; done
for s in "${SETUPS[@]}"; do
  for k in $(seq 1 $RUNS); do
    for f in best.txt config.yaml evaluation.csv evaluation_summary.yaml; do
      cmp -s "$REF/$s/run_$k/$f" "$KILLED/$s/run_$k/$f" || fail "$s/run_$k/$f differs"
    done
    diff <(cut -d, -f1-7 "$REF/$s/run_$k/generations.csv") \
      <(cut -d, -f1-7 "$KILLED/$s/run_$k/generations.csv") >/dev/null ||
      fail "$s/run_$k/generations.csv differs"
  done
  cmp -s "$REF/$s/best_trace.csv" "$KILLED/$s/best_trace.csv" || fail "$s/best_trace.csv differs"
  cmp -s "$REF/$s/best.mp4" "$KILLED/$s/best.mp4" || fail "$s/best.mp4 differs"
  cmp -s "$REF/$s/best.h5" "$KILLED/$s/best.h5" || fail "$s/best.h5 differs"
  cmp -s "$REF/$s/best.html" "$KILLED/$s/best.html" || fail "$s/best.html differs"
done
LEFT=$(find "$KILLED" -name '*.tmp*' -o -name '*.part-*')
[ -z "$LEFT" ] || fail "temporary files left behind: $LEFT"

# the same report tables
"$BIN" report "$KILLED" >"$TMP/report2.log" 2>&1 || fail "report of the resumed campaign exited with $?"
for t in performance mann_whitney sensor_range; do
  for ext in csv md; do
    cmp -s "$REPORT/$t.$ext" "$KILLED/report/$t.$ext" || fail "report table $t.$ext differs after kill and resume"
  done
done

# --- 4. a finished campaign re-run: nothing changes; another campaign in its folder: refused ----
snapshot() { (cd "$1" && find . -type f ! -name log.txt ! -path './report/*' | sort | xargs md5sum); }
snapshot "$REF" >"$TMP/before.md5"
"$BIN" campaign "$CAMPAIGN" --threads 2 --out "$REF" >"$TMP/noop.log" 2>&1 || fail "re-running a finished campaign exited with $?"
snapshot "$REF" >"$TMP/after.md5"
diff "$TMP/before.md5" "$TMP/after.md5" >/dev/null || fail "re-running a finished campaign changed files"
grep -q '^gen ' "$TMP/noop.log" && fail "re-running a finished campaign ran generations again"
sed 's/^runs: 2$/runs: 3/' "$CAMPAIGN" >"$TMP/other.yaml"
"$BIN" campaign "$TMP/other.yaml" --out "$REF" >"$TMP/other.log" 2>&1
[ $? -eq 2 ] || fail "another campaign into a campaign folder did not exit with 2"
grep -q 'holds another campaign' "$TMP/other.log" || fail "no 'holds another campaign' message: $(cat "$TMP/other.log")"

# --- 5. a mistyped key: exit 2 naming file, line, key and the allowed keys; nothing written -------
sed 's/^samples: 5$/sampels: 5/' "$CAMPAIGN" >"$TMP/typo.yaml"
"$BIN" campaign "$TMP/typo.yaml" --out "$TMP/typo" >"$TMP/typo.log" 2>&1
[ $? -eq 2 ] || fail "a mistyped campaign key did not exit with 2"
grep -qF "swarmsense: $TMP/typo.yaml:6: unknown key 'sampels' (did you mean 'samples'?); allowed here: overrides, runs, samples, seed, setups, slurm, video" "$TMP/typo.log" ||
  fail "unexpected message for a mistyped key: $(cat "$TMP/typo.log")"
[ -e "$TMP/typo" ] && fail "a campaign with a mistyped key wrote $TMP/typo"

echo "PASS campaign_test"
