#!/usr/bin/env bash
# `campaign --slurm`'s job scripts with every shell metacharacter the path checks let through
# (`; & | < > ( ) * ? { }`) in the binary's path, the campaign file's and --out, run under a
# fake sbatch, squeue and srun (scripts on PATH that record their arguments, one per line):
# each path reaches sbatch, srun and swarmsense as one argument, nothing else runs (a `:>PWNED`
# in a path would create PWNED if the shell read it), and the runs and the final job finish the
# campaign with its report, as on a cluster. Needs no SLURM.
#
#   bash slurm_quoting_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

BIN=$(readlink -f "${1:?usage: slurm_quoting_test.sh SWARMSENSE_BINARY SOURCE_DIR}")
SRC=$(readlink -f "${2:?usage: slurm_quoting_test.sh SWARMSENSE_BINARY SOURCE_DIR}")
. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
make_temp_dir
on_fail() { show_tails 20 "$TMP"/*.log "$TMP"/calls/*; }

# --- the fakes: each records its arguments; sbatch prints a job id, srun runs its command ------
FAKE=$TMP/fake
CALLS=$TMP/calls
mkdir -p "$FAKE" "$CALLS" "$TMP/cwd"
cat >"$FAKE/sbatch" <<EOF
#!/bin/bash
n=\$(ls "$CALLS" | grep -c '^sbatch' || true)
printf '%s\n' "\$@" >"$CALLS/sbatch.\$n"
echo \$((4242 + n))
EOF
cat >"$FAKE/squeue" <<EOF
#!/bin/bash
printf '%s\n' "\$@" >"$CALLS/squeue"
EOF
# srun: its own options (--x...) recorded and dropped, the command run without --mpi (one rank)
cat >"$FAKE/srun" <<EOF
#!/bin/bash
printf '%s\n' "\$@" >"$CALLS/srun"
while [ "\${1#--}" != "\$1" ]; do shift; done
command=()
for word in "\$@"; do [ "\$word" = --mpi ] || command+=("\$word"); done
exec "\${command[@]}"
EOF
chmod +x "$FAKE/sbatch" "$FAKE/squeue" "$FAKE/srun"

# --- the paths: the binary (a copy), the campaign file and the folder ----------------------------
METAS=';&|<>()*?{}'
BINDIR="$TMP/bin$METAS"
mkdir -p "$BINDIR"
cp "$BIN" "$BINDIR/swarmsense"
SS=$BINDIR/swarmsense
CFDIR="$TMP/cf;:>PWNED;x"
mkdir -p "$CFDIR"
CF=$CFDIR/tiny.yaml
cp "$SRC/tests/campaign/tiny_campaign.yaml" "$CF"
OUT="$TMP/out$METAS"

# Fails unless file $1 holds exactly the lines $2...
expect_lines() {
  local file=$1
  shift
  [ -f "$file" ] || fail "$(basename "$file") was not called"
  diff <(printf '%s\n' "$@") "$file" >"$TMP/diff.log" || fail "$(basename "$file")'s arguments differ: $(cat "$TMP/diff.log")"
}

# --- 1. submission: each script reaches sbatch as one argument --------------------------------------
(cd "$TMP/cwd" && PATH=$FAKE:$PATH "$SS" campaign "$CF" --slurm --ranks 2 --out "$OUT") \
  >"$TMP/submit.log" 2>&1 || fail "campaign --slurm exited with $?"
expect_lines "$CALLS/sbatch.0" --parsable "$OUT/slurm/runs.sbatch"
expect_lines "$CALLS/sbatch.1" --parsable --kill-on-invalid-dep=yes --dependency=afterok:4242 "$OUT/slurm/final.sbatch"

# --- 2. the array's task 0 under srun: the run's command, each path one argument ------------------
(cd "$TMP/cwd" && SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_JOB_ID=4242 SLURM_CPUS_PER_TASK=1 \
  PATH=$FAKE:$PATH bash "$OUT/slurm/runs.sbatch") >"$TMP/task.log" 2>&1 || fail "runs.sbatch exited with $?"
expect_lines "$CALLS/srun" --mpi=pmix --overcommit --ntasks=2 --cpus-per-task=1 \
  "$SS" campaign "$CF" --out "$OUT" --only-run dynamic:1 --threads 1 --mpi
[ -s "$OUT/dynamic/run_1/evaluation_summary.yaml" ] || fail "task 0 did not finish run dynamic:1 in $OUT"

# --- 3. the final job: finish and report in the same folder -----------------------------------------
(cd "$TMP/cwd" && SLURM_JOB_ID=4243 SLURM_CPUS_PER_TASK=1 PATH=$FAKE:$PATH bash "$OUT/slurm/final.sbatch") \
  >"$TMP/final.log" 2>&1 || fail "final.sbatch exited with $?"
[ -s "$OUT/runs.csv" ] || fail "the final job wrote no runs.csv in $OUT"
[ -s "$OUT/report/index.html" ] || fail "the final job wrote no report in $OUT"

# --- 4. one rank: the runs script runs swarmsense itself (this --out, unquoted, would run :>PWNED) ---
OUT1="$TMP/one;:>PWNED;z"
(cd "$TMP/cwd" && "$BIN" campaign "$CF" --slurm --dry-run --out "$OUT1") >"$TMP/dry.log" 2>&1 ||
  fail "campaign --slurm --dry-run exited with $?"
(cd "$TMP/cwd" && SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_JOB_ID=1 SLURM_CPUS_PER_TASK=1 PATH=$FAKE:$PATH \
  bash "$OUT1/slurm/runs.sbatch") >"$TMP/task1.log" 2>&1 || fail "the one-rank runs.sbatch exited with $?"
[ -s "$OUT1/dynamic/run_1/evaluation_summary.yaml" ] || fail "the one-rank task did not finish dynamic:1"

# --- 5. nothing else ran, nothing landed beside the paths ---------------------------------------------
[ -z "$(find "$TMP" -name 'PWNED*' -print -quit)" ] || fail "a path's ';:>PWNED;' ran: $(find "$TMP" -name 'PWNED*')"
for stray in "$TMP/out" "$TMP/one" "$TMP/cf" "$TMP/bin"; do
  [ ! -e "$stray" ] || fail "$stray exists: a path was cut at a metacharacter"
done
echo "ok: $METAS in the binary's, the campaign file's and --out's paths: one argument each"
