#!/usr/bin/env bash
# The optimizer benchmark's summary and figure (report/optimizer_benchmark_figure.py, issue 16)
# on a hand-made benchmark.csv: the GA ends at a median of 2.9 after 1,200 evaluations; CMA-ES
# reaches 3.0 at 600 (half the GA's), novelty never gets there; experiment B has no GA row, so
# it gets no summary. The figure is written as PNG and SVG. A campaign folder's table that is
# empty or has other columns is a DataError naming the file, before any figure.
#
#   bash optimizer_benchmark_figure_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
PYTHON=${SWARMSENSE_PYTHON:-/usr/bin/python3}

cat >"$TMP/benchmark.csv" <<'CSV'
experiment,algorithm,evaluations,seeds,median,q1,q3
a,ga,600,10,2.2,1.5,3.0
a,ga,1200,10,2.9,2.0,4.0
a,cmaes,600,10,3.0,2.3,5.1
a,cmaes,1200,10,5.25,4.5,5.9
a,novelty,600,10,1.0,0.7,1.2
a,novelty,1200,10,1.25,1.0,1.6
b,cmaes,900,10,0.012,0.010,0.015
CSV
"$PYTHON" - "$SRC/report" "$TMP" >"$TMP/summary.txt" 2>"$TMP/err.txt" <<'PY' || fail "python: $(cat "$TMP/err.txt")"
import sys
sys.path.insert(0, sys.argv[1])
import optimizer_benchmark_figure as f
rows = f.read_rows(sys.argv[2] + "/benchmark.csv")
print("\n".join(f.summary(rows)))
print(f.draw(rows, sys.argv[2]))
PY
expected="a: GA final median 2.9 after 1200 evaluations
  cmaes: reaches it after 600 evaluations (0.50 of the GA's)
  ga: reaches it after 1200 evaluations (1.00 of the GA's)
  novelty: does not reach it
optimizer_benchmark"
[[ $(cat "$TMP/summary.txt") == "$expected" ]] || fail "summary: $(cat "$TMP/summary.txt")"
for ext in png svg; do
  [[ -s $TMP/optimizer_benchmark.$ext ]] || fail "no optimizer_benchmark.$ext"
done
# a campaign folder's table that is empty or not the benchmark's: a DataError naming the file
for table in "experiment,algorithm,evaluations,seeds,median,q1,q3" "setup,fitness
ga,1.5"; do
  mkdir -p "$TMP/campaign"
  printf '%s\n' "$table" >"$TMP/campaign/optimizer_benchmark.csv"
  "$PYTHON" - "$SRC/report" "$TMP/campaign" >"$TMP/bad.txt" 2>&1 <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import swarmsense_report as r
from campaign_data import DataError
try:
    r.benchmark_figures(sys.argv[2], sys.argv[2])
    print("no error")
except DataError as error:
    print("DataError:", error)
PY
  grep -q "^DataError: $TMP/campaign/optimizer_benchmark.csv: " "$TMP/bad.txt" ||
    fail "bad table '$table': $(cat "$TMP/bad.txt")"
done
echo "optimizer_benchmark_figure_test: ok"
