#!/usr/bin/env bash
# A worker of `evolve --mpi` that stops answering (SIGSTOP) mid-generation is detected within
# --mpi-timeout: the job ends by itself, non-zero, with a message naming the rank and its host,
# and the checkpoint of the last complete generation is intact, so that `--resume` ends with the
# result of an uninterrupted run. Pauses shorter than the timeout, of a worker or of rank 0
# itself, end nothing. Skips (77) when the binary was built without MPI.
#
#   bash mpi_hang_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
local_mpi  # as root (CI), on the loopback interface
MPIRUN=(mpirun --oversubscribe -np 3)
TIMEOUT=3

JOB=
on_exit() {
  # a job still there, and every process of it, stopped ones included
  for p in $(pgrep -f -- "--out $TMP/hung" ; pgrep -f -- "--resume $TMP/hung"); do
    kill -CONT "$p" 2>/dev/null
    kill -9 "$p" 2>/dev/null
  done
  [ -n "$JOB" ] && kill -9 -- "-$JOB" 2>/dev/null
}
on_fail() { show_tails 20 "$TMP"/*.log; }

"$BIN" evolve "$CONFIG" --mpi >"$TMP/single.log" 2>&1
if grep -q "built without MPI" "$TMP/single.log"; then
  echo "SKIP mpi_hang_test: $BIN was built without MPI"
  exit 77
fi
command -v mpirun >/dev/null || fail "the binary has MPI but mpirun is not installed (openmpi-bin)"

# --mpi-timeout is checked like every flag, and only goes with --mpi
"$BIN" evolve "$CONFIG" --mpi-timeout 5 --out "$TMP/no_mpi" >"$TMP/no_mpi.log" 2>&1
[ $? -eq 2 ] && grep -q -- "--mpi-timeout goes with --mpi" "$TMP/no_mpi.log" ||
  fail "--mpi-timeout without --mpi was not refused clearly"
"${MPIRUN[@]}" "$BIN" evolve "$CONFIG" --mpi --mpi-timeout 0 --out "$TMP/zero" >"$TMP/zero.log" 2>&1 &&
  fail "--mpi-timeout 0 was accepted"
grep -q -- "--mpi-timeout must be an integer in \[1, 86400\], got '0'" "$TMP/zero.log" ||
  fail "no clear message for --mpi-timeout 0"
[ ! -e "$TMP/zero" ] || fail "a refused --mpi-timeout wrote $TMP/zero"

# the pid of rank R of the job working on $TMP/hung
rank_pid() { mpi_rank_pid "$TMP/hung" "$1"; }
# waits until the run has `generations_done` of at least $1 (while job $JOB runs)
wait_for_generation() {
  local start=$SECONDS
  until [ "$(sed -n 's/^generations_done \([0-9]*\)$/\1/p' "$TMP/hung/checkpoint.txt" 2>/dev/null)" -ge "$1" ] 2>/dev/null; do
    kill -0 "$JOB" 2>/dev/null || fail "the job ended before generation $1 was done"
    [ $((SECONDS - start)) -lt 120 ] || fail "generation $1 not done after 120 s"
    sleep 0.05
  done
}

# 1. the uninterrupted run (local: MPI gives the same, tests/mpi/mpi_evolve_test.sh)
GENERATIONS=20
BIG=(--generations "$GENERATIONS" --population 12 --samples 2 --steps 1500)
"$BIN" evolve "$CONFIG" "${BIG[@]}" --threads 2 --out "$TMP/reference" >"$TMP/reference.log" 2>&1 ||
  fail "reference run exited with $?"

# 2. SIGSTOP rank 1 a little into generation 1: the job must end within the timeout
setsid "${MPIRUN[@]}" "$BIN" evolve "$CONFIG" "${BIG[@]}" --threads 1 --mpi \
  --mpi-timeout "$TIMEOUT" --out "$TMP/hung" >"$TMP/hung.log" 2>&1 &
JOB=$!
wait_for_generation 1
sleep 0.1
WORKER=$(rank_pid 1)
[ -n "$WORKER" ] || fail "no rank 1 process found"
kill -STOP "$WORKER"
start=$SECONDS
while kill -0 "$JOB" 2>/dev/null; do
  # the timeout, plus mpirun's time to end the job, on a loaded machine
  [ $((SECONDS - start)) -lt $((TIMEOUT + 30)) ] ||
    fail "the job still runs $((SECONDS - start)) s after rank 1 was stopped (timeout $TIMEOUT s)"
  sleep 0.1
done
wait "$JOB"
rc=$?
JOB=
echo "job ended $((SECONDS - start)) s after SIGSTOP of rank 1 (timeout $TIMEOUT s), exit code $rc"
[ "$rc" -ne 0 ] || fail "the job exited with 0 after a worker hung"
HOST=$(hostname)
grep -q "swarmsense: rank 0: rank 1 on host $HOST sent nothing for $TIMEOUT s while rank 0 waited for its trials (--mpi-timeout $TIMEOUT): it is stopped, hung or cut off; ending the job" "$TMP/hung.log" ||
  fail "no message naming rank 1 and host $HOST"
grep "sent nothing" "$TMP/hung.log"
# mpirun kills the stopped worker as it ends; the kernel may take a moment to remove it
gone_by=$((SECONDS + 10))
while kill -0 "$WORKER" 2>/dev/null && [ "$(ps -o stat= -p "$WORKER")" != "Z" ]; do
  [ "$SECONDS" -lt "$gone_by" ] || fail "the stopped worker $WORKER still exists 10 s after the job ended"
  sleep 0.1
done
done_gens=$(sed -n 's/^generations_done \([0-9]*\)$/\1/p' "$TMP/hung/checkpoint.txt")
[ -n "$done_gens" ] && [ "$done_gens" -ge 1 ] && [ "$done_gens" -lt "$GENERATIONS" ] ||
  fail "checkpoint holds '$done_gens' generations, expected 1..$((GENERATIONS - 1))"

# 3. resume under MPI; rank 0 paused for longer than the timeout and a worker for less than
#    it: neither ends the job, and it ends with the uninterrupted result
setsid "${MPIRUN[@]}" "$BIN" evolve --resume "$TMP/hung" --threads 1 --mpi --mpi-timeout "$TIMEOUT" \
  >"$TMP/resume.log" 2>&1 &
JOB=$!
wait_for_generation $((done_gens + 1))
ZERO=$(rank_pid 0)
[ -n "$ZERO" ] || fail "no rank 0 process found"
kill -STOP "$ZERO"
sleep $((TIMEOUT + 1))
kill -CONT "$ZERO"
wait_for_generation $((done_gens + 2))
WORKER=$(rank_pid 2)
[ -n "$WORKER" ] || { ps -ef | grep -v grep | grep swarmsense >&2; kill -0 "$JOB" && echo "job $JOB runs" >&2; fail "no rank 2 process found"; }
kill -STOP "$WORKER"
sleep 1
kill -CONT "$WORKER"
wait "$JOB" || fail "the resumed job, paused twice, exited with $?"
JOB=
grep -q "^run $TMP/hung: $GENERATIONS generations" "$TMP/resume.log" ||
  fail "resume did not report $GENERATIONS generations"

# the same files as the uninterrupted run (the seconds aside)
diff <(cut -d, -f1-7 "$TMP/reference/generations.csv") <(cut -d, -f1-7 "$TMP/hung/generations.csv") \
  >/dev/null || fail "generations.csv differs from the uninterrupted run"
cmp -s "$TMP/reference/best.txt" "$TMP/hung/best.txt" || fail "best.txt differs"
diff -r "$TMP/reference/genomes" "$TMP/hung/genomes" >/dev/null || fail "genomes/ differs"
strip_seconds() {
  awk '/^history /{h=$2; print; next} h>0 {$7="S"; h--} {print}' "$1" | grep -v '^checksum '
}
diff <(strip_seconds "$TMP/reference/checkpoint.txt") <(strip_seconds "$TMP/hung/checkpoint.txt") \
  >/dev/null || fail "checkpoint.txt differs (seconds aside)"

echo "PASS mpi_hang_test"
