#!/usr/bin/env bash
# bench --sweep: 80 robots at the density of 20 in 10 x 10 m get a 20 m arena (10 * sqrt(80/20))
# and 40 preys, once with the config's packed start and once spread; each is the first row of
# its start, so 1.00x; 1 robot gets the least arena that leaves its prey room; a spec that is
# not robots=N,... or counts above 200 are refused before any figure.
#
#   bash bench_sweep_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"

"$BIN" bench "$SRC/configs/predator_prey/collective.yaml" --seconds 1 --sweep robots=80 >"$TMP/sweep.log" 2>&1 ||
  fail "bench --sweep exited with $?: $(cat "$TMP/sweep.log")"
# rows: robots preys arena start raw/s swarmsense/s overhead us/robot-step vs-first peak-MB
rows=$(awk '$1 == 80' "$TMP/sweep.log")
[ "$(echo "$rows" | wc -l)" = 2 ] || fail "expected 2 rows for 80 robots: $(cat "$TMP/sweep.log")"
echo "$rows" | awk 'NR == 1 && $4 != "packed" {exit 1} NR == 2 && $4 != "spread" {exit 1}' ||
  fail "rows not packed then spread: $rows"
echo "$rows" | awk '$2 != 40 || $3 != "20.0" || $9 != "1.00x" || !($5 > 0) || !($6 > 0) || !($8 > 0) {exit 1}' ||
  fail "expected 40 preys, a 20.0 m arena, 1.00x and positive rates: $rows"
# cost per robot-step = 1e6 / (control steps per second x robots), within print rounding: of
# the cost (0.005) and of the printed whole steps/s (0.5 of $6, which a loaded machine makes small)
echo "$rows" | awk '{c = 1e6 / ($6 * 80); tol = 0.005 + c * 0.5 / $6 + 1e-9
  if (c - $8 > tol || $8 - c > tol) exit 1}' ||
  fail "us/robot-step is not 1e6 / (steps/s x 80): $rows"

# the smallest swarm: 1 robot and 1 prey at constant density would get a 2.2 m arena, which
# leaves the prey no room 1 m (predator.prey_clearance) from the start square and 0.1 m from
# the walls: the arena is the least that does, plus 0.5 m: packed 0.5 + 2 (1 + 0.1) + 0.5 =
# 3.2 m, spread (start square half the arena) 4 (1 + 0.1) + 0.5 = 4.9 m
"$BIN" bench "$SRC/configs/predator_prey/collective.yaml" --seconds 1 --sweep robots=1 >"$TMP/one.log" 2>&1 ||
  fail "bench --sweep robots=1 exited with $?: $(cat "$TMP/one.log")"
rows=$(awk '$1 == 1 && $2 == 1' "$TMP/one.log")
echo "$rows" | awk 'NR == 1 && ($3 != "3.2" || $4 != "packed") {exit 1} NR == 2 && ($3 != "4.9" || $4 != "spread") {exit 1} END {if (NR != 2) exit 1}' ||
  fail "expected a 3.2 m packed and a 4.9 m spread row for 1 robot: $(cat "$TMP/one.log")"
# the largest swarm the sweep takes, and one more
"$BIN" bench "$SRC/configs/predator_prey/collective.yaml" --sweep robots=20,201 >"$TMP/big.log" 2>&1
[ $? -eq 2 ] || fail "robots=201 did not exit with 2"
grep -q "^swarmsense: --sweep: robot counts must be integers in \[1, 200\], got '201'$" "$TMP/big.log" ||
  fail "unclear error: $(cat "$TMP/big.log")"

"$BIN" bench "$SRC/configs/predator_prey/collective.yaml" --sweep preys=5 >"$TMP/bad.log" 2>&1 && fail "robots-less spec accepted"
grep -q "expected robots=N1,N2" "$TMP/bad.log" || fail "unclear error: $(cat "$TMP/bad.log")"
grep -q "raw mj_step" "$TMP/bad.log" && fail "figures printed before the error: $(cat "$TMP/bad.log")"
echo "bench_sweep_test: ok"
