#!/usr/bin/env bash
# Overhead of MPI evaluation: trials per second of `evolve --mpi` with mpirun -np 3 (rank 0
# coordinates, 2 workers x 1 thread) against the local thread pool with 2 threads, on the same
# config and seed (so the same trials), and the bytes sent over the network per generation.
# Runs alternate (local, mpi, local, mpi, ...) so that drifts of the machine hit both alike.
#
#   scripts/bench-mpi.sh [BINARY] [ROUNDS]     (default build/release/swarmsense, 3 rounds)
# Other scales: CONFIG=... FLAGS="--generations 10 ..." scripts/bench-mpi.sh
set -euo pipefail

BIN=${1:-build/release/swarmsense}
ROUNDS=${2:-3}
CONFIG=${CONFIG:-configs/foraging/dynamic.yaml}
read -r -a FLAGS <<<"${FLAGS:---generations 5 --population 40 --samples 5 --steps 500}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
trap 'echo "bench-mpi: a command failed (line $LINENO)" >&2' ERR

# trials per second of a run folder: all its trials over the seconds of all its generations
trials_per_second() {
  awk -F, 'NR > 1 {s += $8; n = $6} END {printf "%.1f", n / s}' "$1/generations.csv"
}

echo "config $CONFIG ${FLAGS[*]}; $(nproc) cores"
# CPU seconds (user + system, every process of the run) of a command, into FILE
TIMEFORMAT='%U %S'
cpu_time() {
  local file=$1
  shift
  { time "$@" >/dev/null 2>&1 </dev/null; } 2>"$file"
}
for round in $(seq "$ROUNDS"); do
  cpu_time "$TMP/local$round.cpu" "$BIN" evolve "$CONFIG" "${FLAGS[@]}" --threads 2 \
    --out "$TMP/local$round"
  cpu_time "$TMP/mpi$round.cpu" mpirun --oversubscribe -np 3 "$BIN" evolve "$CONFIG" \
    "${FLAGS[@]}" --threads 1 --mpi --out "$TMP/mpi$round"
  cmp -s <(cut -d, -f1-7 "$TMP/local$round/generations.csv") \
         <(cut -d, -f1-7 "$TMP/mpi$round/generations.csv") || { echo "results differ!"; exit 1; }
  local_rate=$(trials_per_second "$TMP/local$round")
  mpi_rate=$(trials_per_second "$TMP/mpi$round")
  echo "round $round: local 2 threads $local_rate trials/s, mpi -np 3 (2 x 1 thread) $mpi_rate" \
       "trials/s ($(awk -v l="$local_rate" -v m="$mpi_rate" 'BEGIN {printf "%+.1f", (m / l - 1) * 100}') %)"
done
# overall: every round's trials over every round's seconds, per mode
summary() {
  awk -F, '$1 != "generation" {s += $8; n += $6 - last[FILENAME]; last[FILENAME] = $6}
           END {printf "%.1f", n / s}' "$TMP"/"$1"*/generations.csv
}
local_all=$(summary local)
mpi_all=$(summary mpi)
echo "all rounds: local $local_all trials/s, mpi $mpi_all trials/s," \
     "mpi/local $(awk -v l="$local_all" -v m="$mpi_all" 'BEGIN {printf "%.3f", m / l}')"
# trials per CPU second: the overhead whatever else runs on the machine (mpirun's start-up
# and rank 0 included)
per_cpu_second() {
  local trials
  trials=$(tail -n 1 "$TMP/${1}1/generations.csv" | cut -d, -f6)
  cat "$TMP/$1"*.cpu | awk -v n="$trials" '{s += $1 + $2; k++} END {printf "%.1f", n * k / s}'
}
local_cpu=$(per_cpu_second local)
mpi_cpu=$(per_cpu_second mpi)
echo "trials per CPU second: local $local_cpu, mpi $mpi_cpu," \
     "mpi/local $(awk -v l="$local_cpu" -v m="$mpi_cpu" 'BEGIN {printf "%.3f", m / l}')"
# the same without the fixed cost of starting an MPI job (a job of 10 one-step trials)
TINY=(--generations 1 --population 10 --samples 1 --steps 1)
cpu_time "$TMP/tiny_local.cpu" "$BIN" evolve "$CONFIG" "${TINY[@]}" --threads 2 --out "$TMP/tl"
cpu_time "$TMP/tiny_mpi.cpu" mpirun --oversubscribe -np 3 "$BIN" evolve "$CONFIG" "${TINY[@]}" \
  --threads 1 --mpi --out "$TMP/tm"
start_local=$(awk '{print $1 + $2}' "$TMP/tiny_local.cpu")
start_mpi=$(awk '{print $1 + $2}' "$TMP/tiny_mpi.cpu")
trials=$(tail -n 1 "$TMP/local1/generations.csv" | cut -d, -f6)
echo "start-up CPU seconds: local $start_local, mpi $start_mpi; without them, trials per CPU" \
     "second: $(cat "$TMP"/local[0-9]*.cpu "$TMP"/mpi[0-9]*.cpu | awk -v n="$trials" \
       -v r="$ROUNDS" -v a="$start_local" -v b="$start_mpi" '
       NR <= r {l += $1 + $2 - a} NR > r {m += $1 + $2 - b}
       END {printf "local %.1f, mpi %.1f, mpi/local %.3f", n * r / l, n * r / m, l / m}')"
# bytes per generation, from rank 0's log
grep -ho 'network: [0-9]* bytes.*' "$TMP"/mpi1/log.txt | head -n 1 | sed 's/^/first generation: /'
grep -ho 'network: [0-9]* bytes' "$TMP"/mpi*/log.txt |
  awk '{s += $2; n++} END {printf "bytes per generation: %.0f on average over %d generations\n", s / n, n}'
