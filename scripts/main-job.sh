#!/usr/bin/env bash
# The main job: installs what is missing, builds, evolves experiment A with dynamic sensors on
# a small default (minutes on 2 cores), post-evaluates its best genome, renders a video of it
# (off-screen, no display needed) and prints where the results are. Extra arguments go to
# `swarmsense evolve` (e.g. --generations 50).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
bin=build/release/swarmsense
out=runs/main-job-$(date +%Y%m%d-%H%M%S)
# a reduced scale of the thesis' setup: 100 genomes, 30 generations, 5 samples x 150 s
"$bin" evolve configs/foraging/dynamic.yaml --generations 30 --samples 5 --steps 1500 \
  --out "$out" "$@"
"$bin" evaluate "$out" --samples 100
"$bin" replay "$out" --sample 0 --trace "$out/trace_sample0.csv"
# post-evaluation sample 0 of the best genome as a video: 150 s at 10x = 15 s of H.264
video_ok=1
"$bin" render "$out" --sample 0 --speed 10 -o "$out/best.mp4" || video_ok=0
echo
echo "results in $out:"
echo "  $out/generations.csv          fitness per generation"
echo "  $out/best.txt                 best genome (text)"
echo "  $out/evaluation.csv           post-evaluation, one row per sample"
echo "  $out/evaluation_summary.yaml  mean, sd, median"
echo "  $out/trace_sample0.csv        per-step trace of sample 0"
if ((video_ok)); then
  echo "  $out/best.mp4                 video of sample 0 (best genome, 10x)"
else
  echo "  (no video: swarmsense render failed, see above)"
  exit 1
fi
