#!/usr/bin/env bash
# Restores issue 28's queue folder for a resume (docs/campaigns.md, "Status"): extracts the
# archive archive.sh wrote, and copies back what is published in results/ already (step 1's
# post-evaluations, the post-hoc departures, the A pilots' post-evaluations and range gaps),
# so that queue.sh skips them:
#   scripts/replication/restore.sh MAIN_CHECKOUT [OUT_DIR]     (default runs/replication)
set -euo pipefail
main=${1:?usage: restore.sh MAIN_CHECKOUT [OUT_DIR]}
out=${2:-runs/replication}
archive=$main/results/in_progress/replication-queue.tar.xz
[ -f "$archive" ] || { echo "restore: $archive: missing" >&2; exit 2; }
mkdir -p "$out/replication" "$out/protocol_sensitivity"
tar -C "$out" -xJf "$archive"
cp -r "$main"/results/replication/experiment_a "$main"/results/replication/experiment_b \
  "$main"/results/replication/experiment_c "$out/replication/"
cp "$main/results/experiment_a_powered/range_gap_runs.csv" "$out/replication/experiment_a/"
for d in "$main"/results/protocol_sensitivity/*/; do
  name=$(basename "$d")
  mkdir -p "$out/protocol_sensitivity/$name"
  find "$d" -maxdepth 1 -mindepth 1 ! -name campaign -exec cp -r {} "$out/protocol_sensitivity/$name/" \;
done
echo "restore: $out ready; run scripts/replication/queue.sh $out BINARY"
