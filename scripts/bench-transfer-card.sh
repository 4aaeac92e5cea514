#!/usr/bin/env bash
# Transfer-card timings per fidelity (README, Performance): a one-generation run of experiments
# A, B and C and of the intruder task at the thesis' trial lengths, then `transfer-card` on one
# thread; each target's seconds are the table's last column. Writes only below OUT_DIR.
#
#   scripts/bench-transfer-card.sh [BINARY] [OUT_DIR]   (default build/release/swarmsense, a temp dir)
set -eu
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${1:-$SRC/build/release/swarmsense}
OUT=${2:-$(mktemp -d)}
echo "$(date -u '+%Y-%m-%d %H:%M UTC'), git $(git -C "$SRC" rev-parse --short HEAD), into $OUT"
# scene, config, trial steps, post-evaluation samples per condition
while read -r name config steps samples; do
  "$BIN" evolve "$SRC/configs/$config" --population 6 --generations 1 --samples 1 --steps "$steps" \
    --threads 2 --out "$OUT/run_$name" >"$OUT/evolve_$name.log" 2>&1
  echo "== $name ($config, $steps steps, $samples samples per condition)"
  "$BIN" transfer-card "$OUT/run_$name" --samples "$samples" --pseudo-realities 2 --threads 1
done <<'SCENES'
A foraging/dynamic.yaml 3000 10
C nest_foraging/collective.yaml 5000 3
intruder intruder/collective.yaml 3000 3
B predator_prey/collective.yaml 5000 1
SCENES
