#!/usr/bin/env bash
# Every golden-hash case (tests/run/golden_hash_test.cc) through MPI: the GoogleTest binary
# under mpirun, 3 ranks (rank 0 hands the trials out, ranks 1-2 run them), gives the results
# hash committed in tests/run/golden_hashes.txt for every case. Skips (77) when the binary was
# built without MPI.
#
#   bash mpi_golden_hash_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
# the message of every case that failed, then the logs' ends
on_fail() {
  [ -f "$TMP/mpi.log" ] && grep -A 12 'Failure$' "$TMP/mpi.log" >&2
  show_tails 20 "$TMP"/*.log
}
# the GoogleTest binary beside the swarmsense binary's build folder (tests/CMakeLists.txt)
TESTS=$(dirname "$BIN")/tests/swarmsense_tests
local_mpi  # as root (CI), on the loopback interface

"$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --mpi >"$TMP/single.log" 2>&1
if grep -q "built without MPI" "$TMP/single.log"; then
  echo "SKIP mpi_golden_hash_test: $BIN was built without MPI"
  exit 77
fi
command -v mpirun >/dev/null || fail "the binary has MPI but mpirun is not installed (openmpi-bin)"
[ -x "$TESTS" ] || fail "no GoogleTest binary at $TESTS"

timeout 600 nice mpirun --oversubscribe -np 3 "$TESTS" --gtest_color=no \
  --gtest_filter=GoldenHashMpi.EveryCaseThroughMpi >"$TMP/mpi.log" 2>&1 ||
  fail "mpirun -np 3 exited with $? (a case's message is in the log)"
# rank 0 ran every case (not skipped), and each of the 3 ranks passed
cases=$(sed -n 's/^golden hashes through MPI: \([0-9]*\) cases$/\1/p' "$TMP/mpi.log")
[ -n "$cases" ] && [ "$cases" -gt 0 ] || fail "rank 0 did not report the cases it checked (skipped?)"
[ "$(grep -c '^\[  PASSED  \] 1 test' "$TMP/mpi.log")" -eq 3 ] || fail "not every rank passed"
grep -q '^\[  SKIPPED \]' "$TMP/mpi.log" && fail "the MPI test skipped under mpirun"
echo "PASS mpi_golden_hash_test: $cases cases through MPI give the committed hashes"
