#!/usr/bin/env bash
# Collective vs onboard sensing under faults (issue 17's result): for experiment B's and C's
# campaigns, the best run of the collective and of the onboard setup (setups.csv, best_run),
# post-evaluated by `swarmsense robustness` under message loss 0..50 % and robot failure
# (robots that stop moving) 0..50 %, on the same seeds; then one figure per experiment and
# sweep with both setups' curves.
#
#   scripts/robustness-bc.sh [--samples N] [--threads T] [--out DIR] [--setup-config]
#                            CAMPAIGN_B CAMPAIGN_C [...]
#
# --samples N is per condition (experiment B has 9 combinations of robots and preys).
# --setup-config evaluates in each setup's own config (setups.csv's config column, run from the
# repository's root) instead of the run's: without the campaign's overrides, so at the thesis'
# trial length (500 s) where a campaign evolved on shorter trials (experiment B: 100 s).
#
# Writes DIR (default results/robustness):
#   DIR/<campaign>/<setup>/robustness_<key>.csv, .png, .svg   one setup, one sweep
#   DIR/<campaign>_<key>.png, .svg                           collective and onboard together
# SWARMSENSE (default build/release/swarmsense) is the binary. Each campaign folder must be a
# finished `swarmsense campaign` with setups named collective and onboard.
set -euo pipefail
SAMPLES=100
THREADS=0
OUT=results/robustness
SETUP_CONFIG=0
SWARMSENSE=${SWARMSENSE:-build/release/swarmsense}
SWEEPS=("communication.loss=0,0.1,0.2,0.3,0.4,0.5" "robots.stop_fraction=0,0.1,0.2,0.3,0.4,0.5")
CAMPAIGNS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --samples) SAMPLES=$2; shift 2 ;;
    --threads) THREADS=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --setup-config) SETUP_CONFIG=1; shift ;;
    -*) echo "robustness-bc.sh: unknown flag $1" >&2; exit 2 ;;
    *) CAMPAIGNS+=("${1%/}"); shift ;;
  esac
done
[ ${#CAMPAIGNS[@]} -gt 0 ] || { echo "usage: robustness-bc.sh [--samples N] [--threads T] [--out DIR] CAMPAIGN_DIR..." >&2; exit 2; }

# COLUMN of SETUP's row in CAMPAIGN's setups.csv (best_run, config).
setup_column() {
  local campaign=$1 setup=$2 column=$3
  /usr/bin/python3 - "$campaign/setups.csv" "$setup" "$column" <<'PY'
import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    if row["setup"] == sys.argv[2]:
        print(row[sys.argv[3]]); break
else:
    sys.exit("%s: no setup %s" % (sys.argv[1], sys.argv[2]))
PY
}

for campaign in "${CAMPAIGNS[@]}"; do
  name=$(basename "$campaign")
  for setup in collective onboard; do
    run="$campaign/$setup/run_$(setup_column "$campaign" "$setup" best_run)"
    config=()
    [ "$SETUP_CONFIG" = 0 ] || config=(--config "$(setup_column "$campaign" "$setup" config)")
    for sweep in "${SWEEPS[@]}"; do
      "$SWARMSENSE" robustness "$run" --sweep "$sweep" --samples "$SAMPLES" --threads "$THREADS" \
        "${config[@]}" -o "$OUT/$name/$setup"
    done
  done
  for sweep in "${SWEEPS[@]}"; do
    key=${sweep%%=*}
    /usr/bin/python3 report/robustness_figure.py "$OUT/$name/collective/robustness_$key.csv" \
      "$OUT/$name/onboard/robustness_$key.csv" --label collective --label onboard \
      --out "$OUT/${name}_$key"
  done
done
