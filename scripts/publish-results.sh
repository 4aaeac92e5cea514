#!/usr/bin/env bash
# Copies what issue 14 asks to keep of a finished campaign into results/<name>/:
# the campaign file, campaign.yaml, log.txt, runs.csv, setups.csv (and optimizer_benchmark.csv,
# when the optimizer benchmark's numbers were put beside the campaign), each run's config.yaml,
# generations.csv, evaluation files, best.txt and gap cache, each setup's best trace, video
# and viewer page, and the report. Per-generation genomes and checkpoints stay behind (they
# are what makes a campaign folder large). Refuses any file over 2 MB and a total over 30 MB.
#   scripts/publish-results.sh CAMPAIGN_FILE CAMPAIGN_DIR results/NAME
set -euo pipefail

if [ $# -ne 3 ]; then
  echo "usage: scripts/publish-results.sh CAMPAIGN_FILE CAMPAIGN_DIR results/NAME" >&2
  exit 2
fi
campaign_file=$1 src=$2 dest=$3
for f in "$campaign_file" "$src/runs.csv" "$src/setups.csv" "$src/report/index.html"; do
  [ -f "$f" ] || { echo "publish-results: $f: missing (is the campaign finished and reported?)" >&2; exit 2; }
done

# copies file $1 into folder $2 when it exists
copy_if_there() {
  if [ -f "$1" ]; then cp "$1" "$2"; fi
}

# built beside the destination and renamed over it only when complete
tmp="$dest.tmp-$$"
rm -rf "$tmp"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp"

# campaign-wide files
cp "$campaign_file" "$tmp/campaign_file.yaml"
for f in campaign.yaml log.txt runs.csv setups.csv optimizer_benchmark.csv; do
  copy_if_there "$src/$f" "$tmp/"
done
cp -r "$src/report" "$tmp/report"

# each run's small files (the run folders are listed in runs.csv's run_dir column)
run_dir_column=$(head -1 "$src/runs.csv" | tr ',' '\n' | grep -nx run_dir | cut -d: -f1)
tail -n +2 "$src/runs.csv" | cut -d, -f"$run_dir_column" | while read -r run; do
  mkdir -p "$tmp/$run"
  for f in config.yaml generations.csv best.txt evaluation.csv evaluation_summary.yaml \
           gap_per_generation.csv; do
    copy_if_there "$src/$run/$f" "$tmp/$run/"
  done
  for f in "$src/$run"/evaluation_*.csv "$src/$run"/evaluation_*_summary.yaml; do
    copy_if_there "$f" "$tmp/$run/"
  done
done

# each setup's best trial: trace, video, viewer page (the per-step recording stays behind)
for setup_dir in "$src"/*/; do
  setup=$(basename "$setup_dir")
  [ "$setup" = report ] && continue
  mkdir -p "$tmp/$setup"
  for f in best_trace.csv best.mp4 best.html; do
    copy_if_there "$src/$setup/$f" "$tmp/$setup/"
  done
done

# every file the report's page links must be published too (a page reported where a file
# that is left out, e.g. a large best.html, still existed: report the published folder again)
missing=$(grep -o -E '(href|src)="[^"#:]+"' "$tmp/report/index.html" | sed -E 's/^(href|src)="(.*)"$/\2/' |
  sort -u | while read -r link; do [ -e "$tmp/report/$link" ] || echo "  $link"; done)
if [ -n "$missing" ]; then
  echo "publish-results: $src/report/index.html links files that are not published:" >&2
  echo "$missing" >&2
  exit 1
fi

# the limits of issue 14
big=$(find "$tmp" -type f -size +2M)
if [ -n "$big" ]; then
  echo "publish-results: over 2 MB (compress or leave out):" >&2
  echo "$big" | sed "s|$tmp/|  |" >&2
  exit 1
fi
total_kb=$(du -sk "$tmp" | cut -f1)
if [ "$total_kb" -gt 30720 ]; then
  echo "publish-results: $total_kb KB in all, over 30 MB" >&2
  exit 1
fi

rm -rf "$dest"
mv "$tmp" "$dest"
trap - EXIT
echo "published $src into $dest ($total_kb KB, $(find "$dest" -type f | wc -l) files)"
