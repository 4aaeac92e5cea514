#!/usr/bin/env bash
# bench --threads 2 (issue 32): the speedup comes from one round's own one-thread and
# two-thread figures, so it never reads above 2.00x; eff. is half of it; "per thread" gives
# each thread's rate over that round's one-thread rate, two percentages of at most 100.
#
#   bash bench_threads_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"

"$BIN" bench "$SRC/configs/foraging/fixed.yaml" --seconds 0.5 --threads 2 --fidelity kinematic \
  >"$TMP/bench.log" 2>&1 || fail "bench exited with $?: $(cat "$TMP/bench.log")"
# the row: ... all-threads/s speedup eff. per-thread peak-MB
row=$(awk '$1 == "kinematic"' "$TMP/bench.log")
[ -n "$row" ] || fail "no kinematic row: $(cat "$TMP/bench.log")"
echo "$row" | awk '{speedup = $(NF - 3); eff = $(NF - 2); per = $(NF - 1)
  sub(/x$/, "", speedup); sub(/%$/, "", eff)
  n = split(per, p, "/")
  if (!(speedup > 0 && speedup <= 2.0)) exit 1
  if (eff + 0 < 50 * speedup - 1 || eff + 0 > 50 * speedup + 1) exit 1
  if (n != 2) exit 1
  for (i = 1; i <= 2; ++i) if (!(p[i] > 0 && p[i] <= 100)) exit 1}' ||
  fail "speedup above 2x, eff. not half of it, or per thread not two percentages <= 100: $row"
grep -q "same round" "$TMP/bench.log" || fail "the legend does not say where the speedup comes from"
echo "ok"
