#!/usr/bin/env bash
# `swarmsense report RUN_DIR` on a single run (issue 14, req. 3) and the gap per generation
# (req. 4): a tiny dynamic run's report has the fitness curves, the Figure 3.4 trace (replayed:
# the run has none), the gap per generation (cached in RUN_DIR/gap_per_generation.csv, not
# replayed again) and, once evaluated, the post-evaluation histogram. Generation 0's gap equals
# the mean of range - closest_prey over a replay of genomes/gen_000000.txt, computed here with
# awk. A fixed run has no gap, cleanly; a campaign's report plots its dynamic setups' gaps.
#
#   bash report_run_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"

TINY=(--generations 3 --population 6 --samples 1 --steps 200 --threads 1)

# 1. a tiny dynamic run and its report
RUN=$TMP/dynamic
nice "$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" "${TINY[@]}" --out "$RUN" \
  >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?: $(tail -n 5 "$TMP/evolve.log")"
nice "$BIN" report "$RUN" >"$TMP/report.log" 2>&1 || fail "report exited with $?: $(cat "$TMP/report.log")"
R=$RUN/report
for f in index.html tables.md run.csv run.md trace.csv gap_per_generation.csv \
  figures/fitness_curves.png figures/fitness_curves.svg figures/sensor_range.png \
  figures/sensor_range.svg figures/gap_per_generation.png figures/gap_per_generation.svg; do
  [ -s "$R/$f" ] || fail "report/$f is missing or empty"
done
[ -e "$R/figures/evaluation_histogram.png" ] && fail "a histogram without evaluation.csv"
grep -q 'gap_per_generation.png' "$R/index.html" || fail "the page does not show the gap per generation"
grep -q '0.112' "$R/index.html" || fail "the page does not name the thesis' 0.112 m"
CACHE=$RUN/gap_per_generation.csv
[ "$(head -n 1 "$CACHE")" = "generation,genome,fitness,samples,steps,gap_mean,gap_sd" ] ||
  fail "gap_per_generation.csv header: $(head -n 1 "$CACHE")"
[ "$(($(wc -l <"$CACHE") - 1))" -eq 3 ] || fail "gap_per_generation.csv: not 3 generations"
cmp -s "$CACHE" "$R/gap_per_generation.csv" || fail "the report's gap_per_generation.csv differs from the cache"

# 2. generation 0's gap, by hand: replay its genome on post-evaluation sample 0
nice "$BIN" replay "$RUN" --genome "$RUN/genomes/gen_000000.txt" --sample 0 --trace "$TMP/gen0.csv" \
  >/dev/null 2>&1 || fail "replay of gen_000000.txt failed"
HAND=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  { sum += $(col["range"]) - $(col["closest_prey"]); n++ }
  END { printf "%.17g %d", sum / n, n }' "$TMP/gen0.csv")
CACHED=$(awk -F, 'NR == 2 { print $6, $5, $1, $2, $4 }' "$CACHE")
set -- $HAND $CACHED  # $1 $2: by hand, mean and rows; $3..$7: cached gap, steps, generation, genome, samples
[ "$5 $6 $7" = "0 genomes/gen_000000.txt 1" ] || fail "first cached row: generation $5, genome $6, samples $7"
[ "$2" = "$4" ] || fail "generation 0: $4 steps cached, the trace has $2"
[ "$2" -eq 200 ] || fail "the trace of gen_000000.txt has $2 rows, not 200"
awk -v a="$1" -v b="$3" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * (1 + (a < 0 ? -a : a))) }' ||
  fail "generation 0's gap: cached $3, by hand $1"
# the trace of the report is post-evaluation sample 0 of best.txt
nice "$BIN" replay "$RUN" --sample 0 --trace "$TMP/best.csv" >/dev/null 2>&1 || fail "replay of best.txt failed"
cmp -s "$TMP/best.csv" "$R/trace.csv" || fail "report/trace.csv is not sample 0 of best.txt"

# 3. after evaluate: the histogram; the gaps come from the cache (no replay, cache unchanged)
nice "$BIN" evaluate "$RUN" --samples 4 --threads 1 >/dev/null 2>&1 || fail "evaluate failed"
md5sum "$CACHE" >"$TMP/cache.md5"
nice "$BIN" report "$RUN" >"$TMP/report2.log" 2>&1 || fail "second report exited with $?: $(cat "$TMP/report2.log")"
grep -q replaying "$TMP/report2.log" && fail "the second report replayed genomes again"
md5sum -c --quiet "$TMP/cache.md5" || fail "the second report changed the cache"
[ -s "$R/figures/evaluation_histogram.png" ] && [ -s "$R/figures/evaluation_histogram.svg" ] ||
  fail "no evaluation histogram after evaluate"
awk -F, 'NR == 2 { exit !($12 == 4) }' "$R/run.csv" || fail "run.csv: post_samples is not 4"

# 4. a fixed run: a report without a gap, and nothing cached
FIXED=$TMP/fixed
nice "$BIN" evolve "$SRC/configs/foraging/fixed.yaml" "${TINY[@]}" --out "$FIXED" >/dev/null 2>&1 ||
  fail "evolve of the fixed run failed"
nice "$BIN" report "$FIXED" >"$TMP/fixed.log" 2>&1 || fail "report of the fixed run exited with $?: $(cat "$TMP/fixed.log")"
[ -s "$FIXED/report/figures/fitness_curves.png" ] && [ -s "$FIXED/report/figures/sensor_range.png" ] ||
  fail "the fixed run's report lacks its figures"
[ -e "$FIXED/gap_per_generation.csv" ] || [ -e "$FIXED/report/figures/gap_per_generation.png" ] &&
  fail "a fixed run got a gap per generation"
grep -q 'no dynamic range' "$FIXED/report/index.html" || fail "the fixed run's page does not say why it has no gap"
grep -q ', 0 videos$' "$TMP/fixed.log" ||
  fail "the fixed run without a video: $(cat "$TMP/fixed.log")"
# with best.mp4 in the run folder: the page shows it and the count says so
nice "$BIN" render "$FIXED" --seconds 1 --fps 2 --size 160x120 -o "$FIXED/best.mp4" >/dev/null 2>&1 ||
  fail "render into the fixed run failed"
nice "$BIN" report "$FIXED" >"$TMP/fixed_video.log" 2>&1 || fail "report with a video exited with $?"
grep -q ', 1 video$' "$TMP/fixed_video.log" || fail "report of a run with best.mp4: $(cat "$TMP/fixed_video.log")"
grep -q '<video [^>]*src="../best.mp4"' "$FIXED/report/index.html" || fail "the run page does not show best.mp4"
grep -q 'every figure and video loaded' "$FIXED/report/index.html" && fail "the page shows the load check's text"

# 5. neither a run nor a campaign: refused (exit 2)
mkdir -p "$TMP/empty"
"$BIN" report "$TMP/empty" >/dev/null 2>"$TMP/empty.err"
[ $? -eq 2 ] || fail "report of an empty folder did not exit 2: $(cat "$TMP/empty.err")"

# 6. a campaign: its dynamic setup's best run gets a gap per generation, the fixed one none
CAMPAIGN=$TMP/campaign
nice "$BIN" campaign "$SRC/configs/campaigns/ci_tiny.yaml" --threads 2 --out "$CAMPAIGN" \
  >"$TMP/campaign.log" 2>&1 || fail "campaign exited with $?: $(tail -n 5 "$TMP/campaign.log")"
nice "$BIN" report "$CAMPAIGN" >"$TMP/creport.log" 2>&1 || fail "campaign report exited with $?: $(cat "$TMP/creport.log")"
[ -s "$CAMPAIGN/report/figures/gap_per_generation.png" ] && [ -s "$CAMPAIGN/report/figures/gap_per_generation.svg" ] ||
  fail "the campaign report lacks gap_per_generation"
BEST=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  $1 == "dynamic" { print $1 "/run_" $(col["best_run"]) }' "$CAMPAIGN/setups.csv")
[ -s "$CAMPAIGN/$BEST/gap_per_generation.csv" ] || fail "no cache in the dynamic setup's best run $BEST"
ls "$CAMPAIGN"/fixed/run_*/gap_per_generation.csv >/dev/null 2>&1 && fail "a fixed run of the campaign got a gap"
grep -q '^setup,run,best_run,generation,' "$CAMPAIGN/report/gap_per_generation.csv" ||
  fail "the campaign report's gap_per_generation.csv has no header"

echo "PASS report_run_test"
