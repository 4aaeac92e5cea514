#!/usr/bin/env bash
# The report's Mann-Whitney U wrapper against values computed by hand (report_stats_test.py),
# its per-scenario labels from the binary (scenario_table_test.py), and its scale table and
# rescaled task counts on a hand-made campaign (report_scale_test.py), with Debian's python3
# (which has scipy and matplotlib).
#
#   bash report_stats_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u
BIN=${1:?usage: report_stats_test.sh SWARMSENSE_BINARY SOURCE_DIR}
SRC=${2:?usage: report_stats_test.sh SWARMSENSE_BINARY SOURCE_DIR}
# the binary under test answers the report's `swarmsense scenarios --json` (scenario_table_test.py)
SWARMSENSE_EXE=$BIN PYTHONPATH="$SRC/report" PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 -m unittest discover \
  -s "$SRC/tests/report" -p '*_test.py' -v || { echo "FAIL (report_stats_test)" >&2; exit 1; }
echo "PASS report_stats_test"
