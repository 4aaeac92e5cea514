#!/usr/bin/env bash
# MAP-Elites in the run folder and its report (issue 16): a tiny map_elites run of experiment A
# writes archive.csv (one row per filled cell of the 10 x 10 grid over mean range x mean
# opening, each cell's bins matching its index: cell = range_bin * 10 + opening_bin, and its
# descriptor inside the cell), and `swarmsense report RUN_DIR` draws it as
# figures/archive_heatmap.png. A GA run has no archive and no heatmap.
#
#   bash report_archive_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"

TINY=(--generations 3 --population 8 --samples 1 --steps 200 --threads 1)

RUN=$TMP/map_elites
nice "$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --algorithm map_elites "${TINY[@]}" \
  --out "$RUN" >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?: $(tail -n 5 "$TMP/evolve.log")"
[[ -f $RUN/archive.csv ]] || fail "no archive.csv"
[[ $(head -n 1 "$RUN/archive.csv") == "cell,mean_range_bin,mean_opening_deg_bin,fitness,mean_range,mean_opening_deg" ]] ||
  fail "archive.csv header: $(head -n 1 "$RUN/archive.csv")"
# every row: cell = 10 range_bin + opening_bin, range in [0.3 bin, 0.3 (bin + 1)] m, opening in
# [9 bin, 9 (bin + 1)] degrees (the top ends fall in bin 9)
awk -F, 'NR > 1 { rows++
  if ($1 != 10 * $2 + $3) bad = bad " cell " $1
  if ($5 < 0.3 * $2 - 1e-9 || ($5 > 0.3 * ($2 + 1) + 1e-9)) bad = bad " range " $5
  if ($6 < 9 * $3 - 1e-9 || ($6 > 9 * ($3 + 1) + 1e-9)) bad = bad " opening " $6 }
  END { if (rows < 1 || bad != "") { print rows " rows;" bad; exit 1 } }' "$RUN/archive.csv" ||
  fail "archive.csv rows do not fit their cells"
nice "$BIN" report "$RUN" >"$TMP/report.log" 2>&1 || fail "report exited with $?: $(cat "$TMP/report.log")"
[[ -s $RUN/report/figures/archive_heatmap.png ]] || fail "no archive heatmap: $(cat "$TMP/report.log")"
grep -q "MAP-Elites" "$RUN/report/index.html" || fail "index.html does not show the archive"

# a GA run: no archive, no heatmap
GA=$TMP/ga
nice "$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" "${TINY[@]}" --out "$GA" >/dev/null 2>&1 ||
  fail "GA evolve failed"
[[ ! -e $GA/archive.csv ]] || fail "a GA run wrote archive.csv"
nice "$BIN" report "$GA" >/dev/null 2>&1 || fail "GA report failed"
[[ ! -e $GA/report/figures/archive_heatmap.png ]] || fail "a GA report has a heatmap"
echo "report_archive_test: ok"
