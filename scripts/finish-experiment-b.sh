#!/usr/bin/env bash
# What follows experiment B's campaign (docs/campaigns.md, "After the campaign"): each setup's
# best run post-evaluated at the thesis' 500 s trials (100 samples per combination), the
# scalability test (the best collective run in the 100-robot, 50-prey, 22.3 m arena, 100
# samples), each setup's trace, video and recording made again by this binary (the thesis'
# 20 robots x 10 preys), the report, and results/experiment_b_powered.
#   scripts/finish-experiment-b.sh [CAMPAIGN_DIR [BINARY [CAMPAIGN_FILE [RESULTS_DIR]]]]
# Each evaluation is skipped when its file exists, so re-running after an interruption goes on.
# About 7 min of evaluations on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."

dir=${1:-runs/campaigns/experiment_b_powered}
bin=${2:-build/release/swarmsense}
campaign_file=${3:-configs/campaigns/experiment_b_powered.yaml}
results=${4:-results/experiment_b_powered}
samples=${SAMPLES:-100}
[ -f "$dir/setups.csv" ] || { echo "finish-experiment-b: $dir/setups.csv: missing (is the campaign finished?)" >&2; exit 2; }

# the best run of a setup: setups.csv's best_run column
best_run() {
  awk -F, -v s="$1" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "best_run") c = i; next }
                     $1 == s { print $c }' "$dir/setups.csv"
}

# evaluate SETUP CONFIG_STEM: the setup's best run in configs/predator_prey/CONFIG_STEM.yaml
evaluate() {
  local run="$dir/$1/run_$(best_run "$1")"
  if [ ! -f "$run/evaluation_$2_summary.yaml" ]; then
    "$bin" evaluate "$run" --config "configs/predator_prey/$2.yaml" --samples "$samples" --threads 2
  fi
}

# the thesis' 500 s trials for every setup, then the scalability test
for setup in collective onboard ideal; do evaluate "$setup" "$setup"; done
evaluate collective scaled

# the best runs' trace, video and recording again, by this binary (a campaign makes what is missing)
for setup in collective onboard ideal; do
  rm -f "$dir/$setup/best_trace.csv" "$dir/$setup/best.mp4" "$dir/$setup/best.h5" "$dir/$setup/best.html"
done
"$bin" campaign "$campaign_file" --threads 2 --out "$dir"

"$bin" report "$dir"
scripts/publish-results.sh "$campaign_file" "$dir" "$results"
