#!/usr/bin/env bash
# Issue 28's campaigns and post-evaluations, in the order docs/campaigns.md fixes ("The
# replication at the thesis' level"), one after the other on 2 threads:
#   scripts/replication/queue.sh [OUT_DIR [BINARY]]      (default runs/replication, build/release/swarmsense)
# Run it from a checkout of one commit whose configs/ do not change meanwhile, with a copy of
# that commit's binary; re-running the same command resumes after any interruption (each
# post-evaluation skips the runs it has done, each campaign resumes). Prints a line per step.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-runs/replication}
bin=${2:-build/release/swarmsense}
[ -x "$bin" ] || { echo "queue: $bin: not an executable" >&2; exit 2; }
mkdir -p "$out"

step() { echo "queue: $(date -u +%FT%TZ) $*"; }
# pe CAMPAIGN_DIR OUT [flags]: every run's best genome post-evaluated (post_evaluate_runs.py)
pe() { /usr/bin/python3 scripts/replication/post_evaluate_runs.py --exe "$bin" --threads 2 "$@"; }
# campaign NAME: configs/campaigns/NAME.yaml into OUT_DIR/NAME (resumes)
campaign() { "$bin" campaign "configs/campaigns/$1.yaml" --threads 2 --out "$out/$1"; }

# merge_runs OUT A B: A/runs.csv and B/runs.csv (same columns) as one OUT/runs.csv
merge_runs() {
  [ "$(head -1 "$2/runs.csv")" = "$(head -1 "$3/runs.csv")" ] || { echo "queue: $2, $3: runs.csv columns differ" >&2; exit 1; }
  mkdir -p "$1"
  { cat "$2/runs.csv"; tail -n +2 "$3/runs.csv"; } >"$1/runs.csv.part" && mv "$1/runs.csv.part" "$1/runs.csv"
}

rep=$out/replication
ps=$out/protocol_sensitivity
A=results/experiment_a_powered B=results/experiment_b_powered C=results/experiment_c_powered

step "1: every run at the thesis' trial length, replication seeds"
pe $A $rep/experiment_a --samples 100
pe $C $rep/experiment_c --samples 100
pe $B $rep/experiment_b --samples 50 --set trial.steps=5000

step "2: post-hoc departures on step 1's seeds"
pe $A $ps/a_stop_while_picking --samples 100 --set jbot_compat.stop_while_picking=true
pe $A $ps/a_output_accumulation --samples 100 --set jbot_compat.output_accumulation=true
pe $B $ps/b_exact_triangulation --samples 20 --setups collective --set trial.steps=5000 \
  --set jbot_compat.exact_triangulation=true
pe $B $ps/b_unlimited_communication --samples 20 --setups collective --set trial.steps=5000 \
  --set jbot_compat.unlimited_communication=true
pe $B $ps/b_original_collective --samples 20 --setups collective --set trial.steps=5000 \
  --set jbot_compat.exact_triangulation=true --set jbot_compat.unlimited_communication=true
pe $B $ps/b_output_accumulation --samples 20 --set trial.steps=5000 \
  --set jbot_compat.output_accumulation=true
pe $C $ps/c_output_accumulation --samples 100 --set jbot_compat.output_accumulation=true

step "3: the range gap of every dynamic run"
/usr/bin/python3 report/range_gap_runs.py --exe "$bin" --samples 10 --replication $rep/experiment_a \
  --out $rep/experiment_a/range_gap_runs.csv $A

step "2: re-evolution pilots of A"
for name in pilot_a_stop_while_picking pilot_a_output_accumulation; do
  # done: its post-evaluation table and range gaps are there (restore.sh copies the published ones)
  if [ -f $ps/$name/runs.csv ] && [ -f $ps/$name/range_gap_runs.csv ]; then step "$name: done"; continue; fi
  campaign $name
  pe $out/$name $ps/$name --samples 100
  /usr/bin/python3 report/range_gap_runs.py --exe "$bin" --samples 10 --replication $ps/$name \
    --out $ps/$name/range_gap_runs.csv $out/$name
done

step "2: re-evolution pilot of B"
campaign pilot_b_trial_500s
pe $out/pilot_b_trial_500s $ps/pilot_b_trial_500s --samples 50

step "4: the confirmatory campaigns of B and C (fresh seeds 101-121, post-evaluated with 10100 + k)"
conf=$out/confirmatory
for exp in b c; do
  # B's runs evolve on 100 s and are post-evaluated on 500 s; C's evolve on 500 s
  if [ $exp = b ]; then flags="--samples 50 --set trial.steps=5000"; else flags="--samples 100"; fi
  for part in "" _ideal; do
    campaign experiment_${exp}_confirmatory$part
    pe $out/experiment_${exp}_confirmatory$part $conf/experiment_${exp}${part:-_main} $flags --seed-base 10100
  done
  merge_runs $conf/experiment_$exp $conf/experiment_${exp}_main $conf/experiment_${exp}_ideal
done

step "5: experiment A at 1,000 generations"
campaign experiment_a_long
pe $out/experiment_a_long $rep/experiment_a_long --samples 100

step "2: re-evolution pilot of C"
campaign pilot_c_samples_30
pe $out/pilot_c_samples_30 $ps/pilot_c_samples_30 --samples 100

step "done"
