#!/usr/bin/env bash
# Every optimizer other than the GA (issue 16) gives over MPI (3 ranks: rank 0 and 2 workers of
# 1 thread) the files of a local 2-thread run: generations.csv (seconds aside), genomes/,
# best.txt and, for MAP-Elites, archive.csv (its descriptors travel in the trials' terms).
#
#   bash mpi_optimizers_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
local_mpi  # as root (CI), on the loopback interface

for algorithm in cmaes sep_cmaes openai_es map_elites novelty; do
  flags=(--algorithm "$algorithm" --population 8 --generations 3 --samples 2 --steps 150 --seed 3)
  nice "$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" "${flags[@]}" --threads 2 \
    --out "$TMP/local_$algorithm" >"$TMP/local.log" 2>&1 || fail "$algorithm local: $(tail -3 "$TMP/local.log")"
  timeout 300 nice mpirun --oversubscribe -np 3 "$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" \
    "${flags[@]}" --threads 1 --mpi --out "$TMP/mpi_$algorithm" >"$TMP/mpi.log" 2>&1 ||
    fail "$algorithm mpi: $(tail -3 "$TMP/mpi.log")"
  cmp -s <(cut -d, -f1-7 "$TMP/local_$algorithm/generations.csv") \
    <(cut -d, -f1-7 "$TMP/mpi_$algorithm/generations.csv") || fail "$algorithm: generations.csv differs"
  diff -r "$TMP/local_$algorithm/genomes" "$TMP/mpi_$algorithm/genomes" >/dev/null ||
    fail "$algorithm: genomes/ differ"
  cmp -s "$TMP/local_$algorithm/best.txt" "$TMP/mpi_$algorithm/best.txt" || fail "$algorithm: best.txt differs"
  if [[ $algorithm == map_elites ]]; then
    cmp -s "$TMP/local_$algorithm/archive.csv" "$TMP/mpi_$algorithm/archive.csv" ||
      fail "map_elites: archive.csv differs"
  fi
done
echo "mpi_optimizers_test: ok"
