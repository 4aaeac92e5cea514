#!/usr/bin/env bash
# evolve --mpi gives the results of a local run, whatever the ranks and threads; a worker
# killed mid-generation ends the job (non-zero, a message, no hang) and --resume then ends
# with the uninterrupted result. Skips (77) when the binary was built without MPI.
#
#   bash mpi_evolve_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
local_mpi  # as root (CI), on the loopback interface
MPIRUN=(mpirun --oversubscribe)

JOB=
on_exit() {
  # the killed job's process group, if it is still there
  if [ -n "$JOB" ]; then
    kill -9 -- "-$JOB" 2>/dev/null
    for p in $(pgrep -f -- "--out $TMP/killed"); do kill -9 "$p" 2>/dev/null; done
  fi
}
on_fail() { show_tails 30 "$TMP"/*.log; }

# 0. without MPI in the build: skip; with it, --mpi on one rank is a clear input error
"$BIN" evolve "$CONFIG" --mpi >"$TMP/single.log" 2>&1
rc=$?
if grep -q "built without MPI" "$TMP/single.log"; then
  echo "SKIP mpi_evolve_test: $BIN was built without MPI"
  exit 77
fi
[ "$rc" -eq 2 ] || fail "--mpi on a single rank exited with $rc, not 2"
grep -q "needs at least 2 ranks" "$TMP/single.log" ||
  fail "--mpi on a single rank: no clear message"
command -v mpirun >/dev/null || fail "the binary has MPI but mpirun is not installed (openmpi-bin)"

# the results of a run, without the machine-dependent `seconds` column
same_results() {
  cut -d, -f1-7 "$1/generations.csv" >"$TMP/a.csv"
  cut -d, -f1-7 "$2/generations.csv" >"$TMP/b.csv"
  diff "$TMP/a.csv" "$TMP/b.csv" >"$TMP/csv.diff" ||
    fail "$3: generations.csv differs: $(cat "$TMP/csv.diff")"
  diff "$1/best.txt" "$2/best.txt" >/dev/null || fail "$3: best.txt differs"
  diff -r "$1/genomes" "$2/genomes" >/dev/null || fail "$3: genomes/ differs"
  diff <(strip_seconds "$1/checkpoint.txt") <(strip_seconds "$2/checkpoint.txt") >/dev/null ||
    fail "$3: checkpoint.txt differs (seconds aside)"
}
# a checkpoint without the seconds of its history lines (7th field) and its checksum
strip_seconds() {
  awk '/^history /{h=$2; print; next} h>0 {$7="S"; h--} {print}' "$1" | grep -v '^checksum '
}

# 1. identical to the local run, with 2 workers of 1 or 2 threads and 1 worker of 2 threads
SMALL=(--generations 3 --population 10 --samples 2 --steps 200)
"$BIN" evolve "$CONFIG" "${SMALL[@]}" --threads 2 --out "$TMP/local" >"$TMP/local.log" 2>&1 ||
  fail "local run exited with $?"
for job in "3 1" "3 2" "2 2"; do
  set -- $job
  out=$TMP/mpi_np$1_t$2
  "${MPIRUN[@]}" -np "$1" "$BIN" evolve "$CONFIG" "${SMALL[@]}" --threads "$2" --mpi \
    --out "$out" >"$TMP/mpi_np$1_t$2.log" 2>&1 || fail "mpirun -np $1 --threads $2 exited with $?"
  same_results "$TMP/local" "$out" "mpirun -np $1 --threads $2"
  # rank 0 logs the network traffic of every generation
  [ "$(grep -c 'network: [0-9]* bytes' "$out/log.txt")" -eq 3 ] ||
    fail "mpirun -np $1: log.txt does not give the bytes of each of the 3 generations"
done
echo "mpi runs identical to the local run"

# 2. an error is printed once (by rank 0) and every rank exits non-zero
"${MPIRUN[@]}" -np 3 "$BIN" evolve "$CONFIG" --populaton 10 --mpi >"$TMP/bad.log" 2>&1
rc=$?
[ "$rc" -ne 0 ] || fail "a bad flag under mpirun exited with 0"
[ "$(grep -c 'unknown flag --populaton' "$TMP/bad.log")" -eq 1 ] ||
  fail "the bad flag's message is not printed exactly once"
"${MPIRUN[@]}" -np 3 "$BIN" evolve "$CONFIG" "${SMALL[@]}" --out "$TMP/local" --mpi \
  >"$TMP/exists.log" 2>&1 && fail "an --out folder that holds a run was accepted under mpirun"
[ "$(grep -c 'swarmsense: ' "$TMP/exists.log")" -eq 1 ] ||
  fail "the non-empty --out message is not printed exactly once"

# ranks that load different experiments, or fail to load it, stop the job with one message
"${MPIRUN[@]}" -np 1 "$BIN" evolve "$CONFIG" "${SMALL[@]}" --out "$TMP/split" --mpi : \
  -np 2 "$BIN" evolve "$CONFIG" --generations 3 --population 12 --samples 2 --steps 200 \
  --out "$TMP/split" --mpi \
  >"$TMP/split.log" 2>&1 && fail "ranks with different populations were accepted"
grep -q "the ranks loaded different experiments" "$TMP/split.log" ||
  fail "no message for ranks that loaded different experiments"
"${MPIRUN[@]}" -np 2 "$BIN" evolve "$CONFIG" "${SMALL[@]}" --out "$TMP/split" --mpi : \
  -np 1 "$BIN" evolve "$TMP/missing.yaml" "${SMALL[@]}" --out "$TMP/split" --mpi \
  >"$TMP/missing.log" 2>&1 && fail "a rank without the config was accepted"
grep -q "rank(s) 2 could not load what rank 0 loaded" "$TMP/missing.log" ||
  fail "no message naming the rank that could not load the config"
[ ! -e "$TMP/split" ] || fail "a job stopped at loading wrote $TMP/split"

# 3. kill -9 a worker mid-generation, then resume under MPI with another rank count
GENERATIONS=20  # long enough that the kill lands before the end, even on a loaded machine
BIG=(--generations "$GENERATIONS" --population 12 --samples 2 --steps 1500)
"$BIN" evolve "$CONFIG" "${BIG[@]}" --threads 2 --out "$TMP/reference" >"$TMP/reference.log" 2>&1 ||
  fail "reference run exited with $?"
setsid "${MPIRUN[@]}" -np 3 "$BIN" evolve "$CONFIG" "${BIG[@]}" --threads 1 --mpi \
  --out "$TMP/killed" >"$TMP/killed.log" 2>&1 &
JOB=$!
# the job's rank 1 process: its command line names the run folder and Open MPI sets
# OMPI_COMM_WORLD_RANK in its environment
worker_pid() { mpi_rank_pid "--out $TMP/killed" 1; }
# wait for one generation done, then a little into the next
start=$SECONDS
until grep -q '^generations_done [1-9]' "$TMP/killed/checkpoint.txt" 2>/dev/null; do
  kill -0 "$JOB" 2>/dev/null || fail "the mpi job ended before its first generation"
  [ $((SECONDS - start)) -lt 120 ] || fail "no generation done after 120 s"
  sleep 0.05
done
sleep 0.1
WORKER=$(worker_pid)
[ -n "$WORKER" ] || fail "no rank 1 process found"
kill -9 "$WORKER"
# the job must end by itself, non-zero, with a message
start=$SECONDS
while kill -0 "$JOB" 2>/dev/null; do
  [ $((SECONDS - start)) -lt 30 ] ||
    fail "the job still runs 30 s after its worker was killed (hang)"
  sleep 0.1
done
wait "$JOB"
rc=$?
JOB=
echo "job ended $((SECONDS - start)) s after kill -9 of rank 1, exit code $rc"
[ "$rc" -ne 0 ] || fail "the job exited with 0 after a worker was killed"
grep -q "exited on signal 9" "$TMP/killed.log" || fail "no message about the killed rank"
grep "exited on signal 9" "$TMP/killed.log"
done_gens=$(sed -n 's/^generations_done \([0-9]*\)$/\1/p' "$TMP/killed/checkpoint.txt")
[ "$done_gens" -lt "$GENERATIONS" ] || fail "the run finished before the kill (make it bigger)"
"${MPIRUN[@]}" -np 2 "$BIN" evolve --resume "$TMP/killed" --threads 2 --mpi \
  >"$TMP/resume.log" 2>&1 || fail "resume under mpirun exited with $?"
grep -q "^run $TMP/killed: $GENERATIONS generations" "$TMP/resume.log" ||
  fail "resume did not report $GENERATIONS generations"
same_results "$TMP/reference" "$TMP/killed" "killed and resumed"

echo "PASS mpi_evolve_test"
