#!/usr/bin/env bash
# Measures `swarmsense view` on the 100-robot, 5,000-step scene (configs/predator_prey/scaled.yaml):
# the page's size, its load time in headless Chromium (navigation start to ready, the page's
# own clock) and frames drawn in 2 s of play at 50x (a new step at every display frame), for a
# genome from a tiny collective run (random, as an evolved one: hidden states that vary) and
# one that drives straight ahead (messages and estimates). Not a ctest case: about 2 minutes
# on a quiet machine, with chromium and node. Numbers depend on the machine's load.
#
#   bash tests/view/measure_scaled_view.sh SWARMSENSE_BINARY SOURCE_DIR [RUNS=3]
set -u

BIN=${1:?usage: measure_scaled_view.sh SWARMSENSE_BINARY SOURCE_DIR [RUNS]}
SRC=${2:?usage: measure_scaled_view.sh SWARMSENSE_BINARY SOURCE_DIR [RUNS]}
RUNS=${3:-3}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

"$BIN" evolve "$SRC/configs/predator_prey/collective.yaml" --population 6 --generations 1 --samples 1 \
  --steps 50 --threads 2 --out "$TMP/b" >"$TMP/evolve.log" 2>&1 || { cat "$TMP/evolve.log"; exit 1; }
sed -E 's/^([0-9]+) [^ ]+  # (bias out:.*)$/\1 3  # \2/; t; s/^([0-9]+) [^ ]+  # /\1 0  # /' \
  "$TMP/b/best.txt" >"$TMP/straight.txt"
for genome in "$TMP/b/best.txt" "$TMP/straight.txt"; do
  page=$TMP/$(basename "$genome" .txt).html
  start=$(date +%s.%N)
  "$BIN" view "$TMP/b" --config "$SRC/configs/predator_prey/scaled.yaml" --genome "$genome" -o "$page" >"$TMP/view.log" 2>&1 ||
    { cat "$TMP/view.log"; exit 1; }
  echo "$(basename "$genome"): $(tail -n 1 "$TMP/view.log"), $(stat -c %s "$page") bytes, written in $(echo "$(date +%s.%N) - $start" | bc) s"
  for run in $(seq "$RUNS"); do
    node "$SRC/tests/view/drive_viewer.js" "$page" 2500 7 "" | /usr/bin/python3 -c '
import json, sys
o = json.load(sys.stdin)
print("  load %.0f ms (parsed %.0f ms), play: %d frames in 2 s, %.1f ms to draw one" %
      (o["loadMs"], o["scriptStart"], o["playFrames"], o["playDrawMsMean"]))'
  done
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
