# What the Python tests (tests/python/python_*_test.sh) share, beside tests/lib.sh:
#
#   . "$(dirname "${BASH_SOURCE[0]}")/python_lib.sh"
#   require_python_module "$BIN"   # MODULE_DIR: the built package's folder; else exit 77 (skipped)

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"

# require_python_module SWARMSENSE_BINARY: MODULE_DIR, the folder beside the binary that holds
# the package swarmsense (python/swarmsense/_core*.so); without it the test is skipped (exit
# 77): the module was not built (SWARMSENSE_PYTHON off: no pybind11).
require_python_module() {
  MODULE_DIR=$(dirname "$1")/python
  if ! compgen -G "$MODULE_DIR/swarmsense/_core*.so" >/dev/null; then
    echo "skipped: no Python module in $MODULE_DIR (built with SWARMSENSE_PYTHON, needs pybind11-dev)"
    exit 77
  fi
}
