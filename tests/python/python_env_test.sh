#!/usr/bin/env bash
# The environments (python/swarmsense/envs.py) against the command line: parallel_env driven by
# a numpy CTRNN written from SPEC reproduces `swarmsense replay`'s fitness and trace for
# committed runs of experiments A, B and C to 1e-9 (tests/python/test_env_parity.py), and the
# environments' shapes, rendering and refusals (tests/python/test_envs.py). Exits 77 (skipped)
# when the module was not built (SWARMSENSE_PYTHON off: no pybind11).
#
#   bash python_env_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/python_lib.sh"
start_test "$@"

require_python_module "$BIN"
on_fail() { show_tails 0 "$TMP"/*.log; }

for test in test_env_parity test_envs; do
  PYTHONDONTWRITEBYTECODE=1 PYTHONPATH=$MODULE_DIR:$SRC/tests/python SWARMSENSE_BINARY=$BIN SWARMSENSE_SOURCE=$SRC SWARMSENSE_TMP=$TMP \
    /usr/bin/python3 -m unittest -v "$test" >"$TMP/$test.log" 2>&1 ||
    fail "$test failed"
  echo "$test: $(tail -n 1 "$TMP/$test.log")"
done
grep -h "largest trace difference" "$TMP/test_env_parity.log"
