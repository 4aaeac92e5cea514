#!/usr/bin/env bash
# The Python module (python/swarmsense_module.cc) against the command line on a tiny run:
# exp.evaluate of evolve's generation-0 population gives generations.csv's best and mean,
# exp.post_evaluate gives evaluate's evaluation.csv row for row, and bad input raises
# swarmsense.InputError naming the key (tests/python/test_swarmsense.py). Exits 77 (skipped)
# when the module was not built (SWARMSENSE_PYTHON off: no pybind11).
#
#   bash python_module_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/python_lib.sh"
start_test "$@"

require_python_module "$BIN"
on_fail() { show_tails 20 "$TMP"/*.log; }

# a tiny run: generation 0 of 6 genomes x 2 samples of 100 steps, then 3 post-evaluation samples
RUN=$TMP/run
"$BIN" evolve "$CONFIG" --population 6 --generations 1 --samples 2 --steps 100 --threads 2 \
  --out "$RUN" >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?"
"$BIN" evaluate "$RUN" --samples 3 >"$TMP/evaluate.log" 2>&1 || fail "evaluate exited with $?"

PYTHONPATH=$MODULE_DIR SWARMSENSE_TEST_RUN=$RUN SWARMSENSE_TEST_CONFIG=$CONFIG \
  /usr/bin/python3 -m unittest discover -v -s "$SRC/tests/python" -p test_swarmsense.py >"$TMP/unittest.log" 2>&1 ||
  fail "the module's tests failed: $(cat "$TMP/unittest.log")"
echo "ok: $(tail -n 1 "$TMP/unittest.log")"
