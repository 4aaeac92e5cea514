#!/usr/bin/env bash
# Issue 30.3's transfer study of one finished campaign: a working copy of the campaign (its
# small files only: no videos, viewer pages, traces or report), a transfer card in each of its
# run folders (`transfer-card RUN --samples S --pseudo-realities K --seed SEED`, skipped where
# the run already has one, so re-running resumes), then report/transfer_study.py's tables.
# The same --seed draws the same K realities for every run, so setups meet the same physics.
#
#   scripts/transfer-study.sh CAMPAIGN_DIR WORK_DIR OUT_DIR [BINARY]
#   env: SAMPLES (default 30), REALITIES (8), SEED (1), THREADS (1)
set -euo pipefail
if [ $# -lt 3 ] || [ $# -gt 4 ]; then
  echo "usage: scripts/transfer-study.sh CAMPAIGN_DIR WORK_DIR OUT_DIR [BINARY]" >&2
  exit 2
fi
SRC=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
campaign=$1 work=$2 out=$3 bin=${4:-$SRC/build/release/swarmsense}
samples=${SAMPLES:-30} realities=${REALITIES:-8} seed=${SEED:-1} threads=${THREADS:-1}
for f in "$campaign/runs.csv" "$campaign/setups.csv"; do
  [ -f "$f" ] || { echo "transfer-study: $f: missing (is the campaign finished?)" >&2; exit 2; }
done
[ -x "$bin" ] || { echo "transfer-study: $bin: not an executable" >&2; exit 2; }

# the working copy: every file but videos, viewer pages, traces and reports (cards stay)
mkdir -p "$work"
(cd "$campaign" && find . -type f ! -name '*.mp4' ! -name '*.html' ! -name 'best_trace.csv' \
  ! -path './report/*' ! -path '*/genomes/*' ! -name 'checkpoint*' -print0) |
  while IFS= read -r -d '' f; do
    # copied beside its place and renamed, so a stopped copy leaves no half file to skip later
    [ -f "$work/$f" ] || { mkdir -p "$work/$(dirname "$f")" && cp "$campaign/$f" "$work/$f.part" &&
      mv "$work/$f.part" "$work/$f"; }
  done

# a card in every run folder listed in runs.csv (its run_dir column)
column=$(head -1 "$work/runs.csv" | tr ',' '\n' | grep -nx run_dir | cut -d: -f1)
runs=$(tail -n +2 "$work/runs.csv" | cut -d, -f"$column")
total=$(echo "$runs" | wc -l) count=0
for run in $runs; do
  count=$((count + 1))
  if [ -f "$work/$run/transfer_card.csv" ]; then continue; fi
  echo "$(date -u +%H:%M:%S) card $count of $total: $run"
  "$bin" transfer-card "$work/$run" --samples "$samples" --pseudo-realities "$realities" \
    --seed "$seed" --threads "$threads" > "$work/$run/transfer_card.log" 2>&1 ||
    { echo "transfer-study: $run failed, see $work/$run/transfer_card.log" >&2; exit 1; }
done

# the study's tables
/usr/bin/python3 "$SRC/report/transfer_study.py" "$work" "$out"
