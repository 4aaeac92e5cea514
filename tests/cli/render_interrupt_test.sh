#!/usr/bin/env bash
# Ctrl-C during `render` before its first frame (while the trial's frame is simulated: a
# 200,000-step trial) says so in one line, exits 130 and leaves no video nor part of one.
#
#   bash render_interrupt_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u
set -m  # a background job of its own, which does not ignore SIGINT

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"

"$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --population 6 --generations 1 --samples 1 \
  --steps 200000 --threads 2 --out "$TMP/run" >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?"
"$BIN" render "$TMP/run" --size 64x48 -o "$TMP/v.mp4" >"$TMP/out.log" 2>"$TMP/err.log" &
PID=$!
# interrupt once render says it is rendering (its handlers are installed before that line;
# a fixed sleep raced them on a loaded machine)
for _ in $(seq 200); do grep -q '^rendering ' "$TMP/out.log" 2>/dev/null && break; sleep 0.1; done
grep -q '^rendering ' "$TMP/out.log" || fail "render printed no 'rendering' line in 20 s: $(cat "$TMP/err.log")"
kill -INT "$PID"
wait "$PID"
code=$?
PID=
[ "$code" -eq 130 ] || fail "exit code $code, not 130: $(cat "$TMP/err.log")"
[ "$(cat "$TMP/err.log")" = "swarmsense: interrupted by SIGINT; $TMP/v.mp4 was not written" ] ||
  fail "stderr: '$(cat "$TMP/err.log")'"
[ -z "$(find "$TMP" -maxdepth 1 -name 'v.mp4*' -print -quit)" ] || fail "left: $(find "$TMP" -name 'v.mp4*')"
echo "render_interrupt_test: ok"
