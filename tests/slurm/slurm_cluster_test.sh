#!/usr/bin/env bash
# swarmsense on a real SLURM: a single-node cluster (munged, slurmctld, slurmd: this machine,
# tests/slurm/slurm_cluster.sh) runs
#   1. `campaign --slurm`: a tiny campaign as a job array (submitting it again at once is
#      refused); one task is cancelled (scancel) mid-run, so the final job never runs; once
#      the queue is empty, re-submitting runs only that task and the final job; every file
#      (runs.csv, each run's, the traces, videos, records) and the report's tables equal a
#      local `campaign` and `report`'s, the seconds and logs aside;
#   2. `campaign --slurm --ranks 2`: each run under `srun --mpi=pmix` with --mpi, the same files
#      (and an unknown --partition refused with sbatch's message);
#   3. scripts/slurm/evolve.sbatch: `evolve --mpi` under srun, cancelled mid-run and submitted
#      again (it resumes), equal to a local evolve.
# Skips (77) when the daemons cannot start here (not root, slurm-wlm or munge missing, no
# loopback), or when the binary was built without MPI.
#
#   bash slurm_cluster_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

BIN=$(readlink -f "${1:?usage: slurm_cluster_test.sh SWARMSENSE_BINARY SOURCE_DIR}")
SRC=$(readlink -f "${2:?usage: slurm_cluster_test.sh SWARMSENSE_BINARY SOURCE_DIR}")
HELPER=$SRC/tests/slurm/slurm_cluster.sh

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
local_mpi  # as root (CI), on the loopback interface
make_temp_dir
CLUSTER=$TMP/cluster
on_exit() {
  # this private cluster's jobs, ended before its daemons (a job's processes outlive slurmd)
  if [ -n "${SLURM_CONF:-}" ]; then
    scancel --quiet --user="$(id -un)" 2>/dev/null
    for _ in $(seq 1 60); do [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break; sleep 0.5; done
  fi
  bash "$HELPER" stop "$CLUSTER"
}
on_fail() {
  show_tails 15 "$TMP"/*.log "$TMP"/*/slurm/logs/*.out "$TMP"/*.out
  [ -n "${SLURM_CONF:-}" ] && { echo "--- squeue" >&2; squeue >&2; }
  [ -f "$CLUSTER/slurmctld.log" ] && { echo "--- slurmctld.log" >&2; tail -n 15 "$CLUSTER/slurmctld.log" >&2; }
}

# --- the cluster, or a skip ---------------------------------------------------------------------
if ! "$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --mpi 2>&1 | grep -q "needs at least 2 ranks"; then
  echo "SKIP slurm_cluster_test: $BIN was built without MPI"
  exit 77
fi
started=$SECONDS
mkdir -p "$CLUSTER"
bash "$HELPER" start "$CLUSTER" >"$TMP/cluster.log" 2>&1
rc=$?
if [ "$rc" -eq 3 ]; then
  echo "SKIP slurm_cluster_test: the single-node SLURM cluster cannot start here:"
  sed 's/^/  /' "$TMP/cluster.log"
  exit 77
fi
[ "$rc" -eq 0 ] || fail "slurm_cluster.sh start exited with $rc"
. "$CLUSTER/env.sh"
echo "cluster up in $((SECONDS - started)) s: $(sinfo -h -o '%n %c CPUs %t')"

# Waits until squeue lists no job (at most $1 s).
wait_for_empty_queue() {
  local start=$SECONDS
  while [ -n "$(squeue -h -o %i)" ]; do
    [ $((SECONDS - start)) -lt "$1" ] || fail "jobs still queued after $1 s: $(squeue -h -o '%i %T %r' | tr '\n' ';')"
    sleep 0.5
  done
}
# Waits until RUN_DIR's checkpoint holds at least $2 generations (at most 120 s).
wait_for_generation() {
  local start=$SECONDS
  until [ "$(sed -n 's/^generations_done \([0-9]*\)$/\1/p' "$1/checkpoint.txt" 2>/dev/null)" -ge "$2" ] 2>/dev/null; do
    [ $((SECONDS - start)) -lt 120 ] || fail "$1: no generation $2 after 120 s"
    sleep 0.05
  done
}
# The number after "submitted job array" / "submitted final job" in a log.
job_id() { sed -n "s/^submitted $2 \([0-9]*\).*/\1/p" "$1"; }
# A run's results without its seconds: generations.csv's first 7 columns, the checkpoint without
# its history's seconds (7th field) and checksum.
strip_seconds() {
  awk '/^history /{h=$2; print; next} h>0 {$7="S"; h--} {print}' "$1" | grep -v '^checksum '
}
same_run() {
  diff <(cut -d, -f1-7 "$1/generations.csv") <(cut -d, -f1-7 "$2/generations.csv") >/dev/null ||
    fail "$3: generations.csv differs"
  diff <(strip_seconds "$1/checkpoint.txt") <(strip_seconds "$2/checkpoint.txt") >/dev/null ||
    fail "$3: checkpoint.txt differs (seconds aside)"
  cmp -s "$1/best.txt" "$2/best.txt" || fail "$3: best.txt differs"
  diff -r "$1/genomes" "$2/genomes" >/dev/null || fail "$3: genomes/ differs"
}
# Every file of campaign folder $2 as in $1: runs.csv without seconds, each run, the rest byte
# for byte (logs, the report and the job scripts aside).
same_campaign() {
  diff <(cut -d, -f1-18 "$1/runs.csv") <(cut -d, -f1-18 "$2/runs.csv") >/dev/null ||
    fail "$3: runs.csv differs: $(diff <(cut -d, -f1-18 "$1/runs.csv") <(cut -d, -f1-18 "$2/runs.csv"))"
  local f files=0
  while read -r f; do
    case "$f" in
      */generations.csv | */checkpoint.txt | ./runs.csv | */log.txt | ./log.txt | */.lock | ./.lock) ;;
      *) cmp -s "$1/$f" "$2/$f" || fail "$3: $f differs"; files=$((files + 1)) ;;
    esac
  done < <(cd "$1" && find . -type f ! -path './report/*' ! -path './slurm/*')
  for run in "$1"/*/run_*; do same_run "$run" "$2/${run#"$1"/}" "$3: ${run#"$1"/}"; done
  local listed
  listed=$(diff <(cd "$1" && find . -type f ! -path './report/*' ! -name log.txt ! -name .lock | sort) \
    <(cd "$2" && find . -type f ! -path './report/*' ! -path './slurm/*' ! -name log.txt ! -name .lock | sort))
  [ -z "$listed" ] || fail "$3: the two campaigns hold different files: $listed"
  echo "$3: $files files byte for byte, runs.csv and every run's results equal"
}

# --- 1. a campaign as a job array, one task cancelled, then re-submitted ---------------------------
# ci_tiny with 1,000-step trials and 30 generations: a run takes 2 s or more (about 70 ms a
# generation on a quiet core), long enough for a cancel sent after its first generation to
# land inside it
GENERATIONS=30
CAMPAIGN=$TMP/tiny.yaml
sed -e 's/trial.steps: 200$/trial.steps: 1000/' \
  -e "s/evolution.generations: 3\$/evolution.generations: $GENERATIONS/" \
  "$SRC/configs/campaigns/ci_tiny.yaml" >"$CAMPAIGN"
grep -q "generations: $GENERATIONS" "$CAMPAIGN" && grep -q "steps: 1000" "$CAMPAIGN" ||
  fail "could not make $CAMPAIGN"
"$BIN" campaign "$CAMPAIGN" --threads 2 --out "$TMP/local" >"$TMP/local.log" 2>&1 ||
  fail "the local campaign exited with $?"

SL=$TMP/sl
"$BIN" campaign "$CAMPAIGN" --slurm --out "$SL" --time 10 --cpus-per-task 1 >"$TMP/submit1.log" 2>&1 ||
  fail "campaign --slurm exited with $?"
cat "$TMP/submit1.log"
ARRAY=$(job_id "$TMP/submit1.log" "job array")
FINAL=$(job_id "$TMP/submit1.log" "final job")
[ -n "$ARRAY" ] && [ -n "$FINAL" ] || fail "no job ids in the output of campaign --slurm"
grep -qx '#SBATCH --array=0-3' "$SL/slurm/runs.sbatch" || fail "the first array is not 0-3"
# submitting again while those jobs are queued (the final job waits for the array) is refused
"$BIN" campaign "$CAMPAIGN" --slurm --out "$SL" --time 10 >"$TMP/early.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] && grep -q "job(s) $ARRAY $FINAL of this campaign's last submission .* are still queued or running" "$TMP/early.log" ||
  fail "a submission while the last one's jobs are queued was not refused (exit $rc): $(cat "$TMP/early.log")"
# task 1 is run fixed:1: cancel it once its first generation is done
wait_for_generation "$SL/fixed/run_1" 1
scancel "${ARRAY}_1" || fail "scancel ${ARRAY}_1 exited with $?"
echo "cancelled task ${ARRAY}_1 (fixed:1) after its generation 1"
wait_for_empty_queue 180
# the final job never ran: its dependency failed and it was removed
[ ! -e "$SL/runs.csv" ] || fail "the final job ran although task 1 was cancelled"
[ ! -e "$SL/slurm/logs/final.out" ] || fail "the final job wrote its log although task 1 was cancelled"
grep -q "CANCELLED" "$SL/slurm/logs/task_1.out" || fail "task 1's log does not say it was cancelled"
done_gens=$(sed -n 's/^generations_done \([0-9]*\)$/\1/p' "$SL/fixed/run_1/checkpoint.txt")
[ "$done_gens" -lt "$GENERATIONS" ] || fail "fixed:1 finished before the cancel (make it longer)"
for r in dynamic/run_1 dynamic/run_2 fixed/run_2; do
  [ -s "$SL/$r/evaluation_summary.yaml" ] || fail "$r did not finish in the first submission"
done
echo "first submission: 3 runs finished, fixed:1 stopped at generation $done_gens, no final job"

# re-submitted: only task 1, then the final job
"$BIN" campaign "$CAMPAIGN" --slurm --out "$SL" --time 10 --cpus-per-task 1 >"$TMP/submit2.log" 2>&1 ||
  fail "the second campaign --slurm exited with $?"
cat "$TMP/submit2.log"
grep -q "1 of 4 runs to do (array 1," "$TMP/submit2.log" || fail "the second submission is not of task 1 alone"
grep -qx '#SBATCH --array=1' "$SL/slurm/runs.sbatch" || fail "the second array is not task 1 alone"
wait_for_empty_queue 300
grep -q "resuming at generation $done_gens" "$SL/slurm/logs/task_1.out" ||
  fail "task 1 did not resume fixed:1 at generation $done_gens"
grep -q "swarmsense: final job" "$SL/slurm/logs/final.out" || fail "the final job did not run"
[ -s "$SL/report/index.html" ] || fail "the final job wrote no report"
"$BIN" report "$TMP/local" >"$TMP/local_report.log" 2>&1 || fail "report of the local campaign exited with $?"
same_campaign "$TMP/local" "$SL" "campaign --slurm (cancelled and re-submitted)"
for t in performance mann_whitney sensor_range; do
  for ext in csv md; do
    cmp -s "$TMP/local/report/$t.$ext" "$SL/report/$t.$ext" || fail "report table $t.$ext differs"
  done
done

# --- 2. each run on 2 MPI ranks under srun ------------------------------------------------------
sed -e 's/^runs: 2$/runs: 1/' -e '/^  fixed:$/,/^    config: .*fixed.yaml$/d' "$SRC/configs/campaigns/ci_tiny.yaml" >"$TMP/one.yaml"
"$BIN" campaign "$TMP/one.yaml" --threads 2 --out "$TMP/one_local" >"$TMP/one_local.log" 2>&1 ||
  fail "the local one-run campaign exited with $?"
# a partition the cluster does not have: sbatch's own message, exit 2, nothing queued
"$BIN" campaign "$TMP/one.yaml" --slurm --partition nowhere --out "$TMP/one_nowhere" >"$TMP/nowhere.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] && grep -q "swarmsense: sbatch refused the job array (.*runs.sbatch): sbatch: error: invalid partition specified: nowhere" "$TMP/nowhere.log" ||
  fail "an unknown partition was not refused with sbatch's message (exit $rc): $(cat "$TMP/nowhere.log")"
[ -z "$(squeue -h -o %i)" ] || fail "a refused submission left jobs queued"
"$BIN" campaign "$TMP/one.yaml" --slurm --ranks 2 --cpus-per-task 1 --time 10 --out "$TMP/one_mpi" \
  >"$TMP/one_submit.log" 2>&1 || fail "campaign --slurm --ranks 2 exited with $?"
grep -q "array 0, 2 ranks x 1 CPU each" "$TMP/one_submit.log" || fail "unexpected submission: $(cat "$TMP/one_submit.log")"
wait_for_empty_queue 180
grep -q "mpi: 1 workers (ranks 1-1)" "$TMP/one_mpi/slurm/logs/task_0.out" ||
  fail "the run of campaign --ranks 2 did not run on MPI ranks"
"$BIN" report "$TMP/one_local" >"$TMP/one_report.log" 2>&1 || fail "report of the one-run campaign exited with $?"
same_campaign "$TMP/one_local" "$TMP/one_mpi" "campaign --slurm --ranks 2"

# --- 3. evolve --mpi through scripts/slurm/evolve.sbatch, cancelled and submitted again ------------
CONFIG=$SRC/configs/foraging/dynamic.yaml
SCALE=(--generations 20 --population 12 --samples 2 --steps 1500)
"$BIN" evolve "$CONFIG" "${SCALE[@]}" --threads 2 --out "$TMP/evolve_local" >"$TMP/evolve_local.log" 2>&1 ||
  fail "the local evolve exited with $?"
SUBMIT=(sbatch --parsable --nodes=1 --cpus-per-task=1 --time=10 --output="$TMP/evolve-%j.out")
export SWARMSENSE=$BIN
JOB=$("${SUBMIT[@]}" "$SRC/scripts/slurm/evolve.sbatch" "$CONFIG" "$TMP/evolve_slurm" "${SCALE[@]}") ||
  fail "sbatch evolve.sbatch exited with $?"
wait_for_generation "$TMP/evolve_slurm" 2
scancel "$JOB"
wait_for_empty_queue 120
first=$(sed -n 's/^generations_done \([0-9]*\)$/\1/p' "$TMP/evolve_slurm/checkpoint.txt")
[ "$first" -lt 20 ] || fail "evolve.sbatch finished before the cancel (make it longer)"
echo "evolve.sbatch job $JOB cancelled at generation $first"
JOB=$("${SUBMIT[@]}" "$SRC/scripts/slurm/evolve.sbatch" "$CONFIG" "$TMP/evolve_slurm" "${SCALE[@]}") ||
  fail "sbatch evolve.sbatch (again) exited with $?"
wait_for_empty_queue 180
grep -q "mpi: 1 workers (ranks 1-1)" "$TMP/evolve-$JOB.out" || fail "evolve.sbatch did not run evolve --mpi"
grep -q "continuing at generation $first" "$TMP/evolve-$JOB.out" || fail "evolve.sbatch did not resume"
grep -q "^run $TMP/evolve_slurm: 20 generations" "$TMP/evolve-$JOB.out" || fail "the resumed run did not end"
same_run "$TMP/evolve_local" "$TMP/evolve_slurm" "evolve.sbatch"
echo "evolve.sbatch (cancelled, resubmitted) equals the local evolve"

echo "PASS slurm_cluster_test ($((SECONDS - started)) s)"
