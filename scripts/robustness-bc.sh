#!/usr/bin/env bash
# Collective vs onboard sensing under faults (issue 17's result): for experiment B's and C's
# campaigns, the best run of the collective and of the onboard setup (setups.csv, best_run),
# post-evaluated by `swarmsense robustness` under message loss 0..50 % and robot failure
# (robots that stop moving) 0..50 %, on the same seeds; then one figure per experiment and
# sweep with both setups' curves.
#
#   scripts/robustness-bc.sh [--samples N] [--threads T] [--out DIR] CAMPAIGN_B CAMPAIGN_C [...]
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
SWARMSENSE=${SWARMSENSE:-build/release/swarmsense}
SWEEPS=("communication.loss=0,0.1,0.2,0.3,0.4,0.5" "robots.stop_fraction=0,0.1,0.2,0.3,0.4,0.5")
CAMPAIGNS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --samples) SAMPLES=$2; shift 2 ;;
    --threads) THREADS=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    -*) echo "robustness-bc.sh: unknown flag $1" >&2; exit 2 ;;
    *) CAMPAIGNS+=("${1%/}"); shift ;;
  esac
done
[ ${#CAMPAIGNS[@]} -gt 0 ] || { echo "usage: robustness-bc.sh [--samples N] [--threads T] [--out DIR] CAMPAIGN_DIR..." >&2; exit 2; }

# The best run of SETUP in CAMPAIGN (setups.csv's best_run column).
best_run() {
  local campaign=$1 setup=$2
  /usr/bin/python3 - "$campaign/setups.csv" "$setup" <<'PY'
import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    if row["setup"] == sys.argv[2]:
        print(row["best_run"]); break
else:
    sys.exit("%s: no setup %s" % (sys.argv[1], sys.argv[2]))
PY
}

for campaign in "${CAMPAIGNS[@]}"; do
  name=$(basename "$campaign")
  for setup in collective onboard; do
    run="$campaign/$setup/run_$(best_run "$campaign" "$setup")"
    for sweep in "${SWEEPS[@]}"; do
      "$SWARMSENSE" robustness "$run" --sweep "$sweep" --samples "$SAMPLES" --threads "$THREADS" \
        -o "$OUT/$name/$setup"
    done
  done
  for sweep in "${SWEEPS[@]}"; do
    key=${sweep%%=*}
    /usr/bin/python3 report/robustness_figure.py "$OUT/$name/collective/robustness_$key.csv" \
      "$OUT/$name/onboard/robustness_$key.csv" --label collective --label onboard \
      --out "$OUT/${name}_$key"
  done
done
