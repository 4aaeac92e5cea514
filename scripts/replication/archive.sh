#!/usr/bin/env bash
# Archives issue 28's unfinished queue folder so that a later session can resume it
# (docs/campaigns.md, "Budget and order"):
#   scripts/replication/archive.sh QUEUE_OUT_DIR COMMIT [ARCHIVE]
# writes ARCHIVE (default results/in_progress/replication-queue.tar.xz) whole (temporary file,
# rename) with every file of QUEUE_OUT_DIR but the per-generation genomes (kept for
# experiment_a_long, whose per-generation range gap needs them), the HDF5 recordings and the
# videos and viewer pages (a resumed campaign makes them again), and what is published in
# results/ already (step 1, the post-hoc rows, the A pilots: restore.sh copies them back), plus
# QUEUE_COMMIT naming the commit whose binary ran the queue. Resume: check that commit out,
# build it, run scripts/replication/restore.sh there, re-run scripts/replication/queue.sh.
set -euo pipefail
dir=${1:?usage: archive.sh QUEUE_OUT_DIR COMMIT [ARCHIVE]}
commit=${2:?usage: archive.sh QUEUE_OUT_DIR COMMIT [ARCHIVE]}
archive=${3:-results/in_progress/replication-queue.tar.xz}
[ -d "$dir" ] || { echo "archive: $dir: no such folder" >&2; exit 2; }
mkdir -p "$(dirname "$archive")"
echo "$commit" >"$dir/QUEUE_COMMIT"
tar -C "$dir" -cJf "$archive.part" --exclude='*.h5' --exclude='*.part-*' --exclude='*.mp4' --exclude='best.html' \
  --exclude='./pilot_*/*/run_*/genomes' --exclude='./experiment_*_confirmatory/*/run_*/genomes' --exclude='./experiment_*_confirmatory_ideal/*/run_*/genomes' \
  --exclude='./replication' --exclude='./protocol_sensitivity' --exclude='./pilot_a_*' .
mv "$archive.part" "$archive"
echo "archive: wrote $archive ($(du -h "$archive" | cut -f1))"
