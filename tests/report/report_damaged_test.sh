#!/usr/bin/env bash
# `swarmsense report` on damaged campaign data: exit 2 and one line naming the file and line;
# the earlier report stays exactly as it was and nothing else is written (the report is built
# in a temporary folder and renamed over the old one only when complete). An internal failure
# of the report program: exit 1, one line naming the log with the traceback.
#
#   bash report_damaged_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"

# a campaign and its report
GOOD=$TMP/good
"$BIN" campaign "$SRC/configs/campaigns/ci_tiny.yaml" --threads 2 --out "$GOOD" \
  >"$TMP/campaign.log" 2>&1 || fail "campaign exited with $?: $(tail -n 5 "$TMP/campaign.log")"
"$BIN" report "$GOOD" >"$TMP/report.log" 2>&1 || fail "report exited with $?: $(cat "$TMP/report.log")"

# Damages a copy of the campaign with COMMAND (run in it), reports it, and expects exit 2
# with exactly MESSAGE ({C} = the copy), its report untouched and nothing else written.
expect_refused() {
  local name=$1
  refused_on_damaged_copy "$name" "$GOOD" "$2" "$3" report "{C}"
  [ -z "$(ls -d "$C"/report.* 2>/dev/null)" ] || fail "$name: a temporary report folder was left"
  # into a new folder (once): not even the folder appears
  if [ "$name" = short_row ]; then
    "$BIN" report "$C" --out "$TMP/$name.new" >/dev/null 2>&1
    [ -e "$TMP/$name.new" ] && fail "$name: --out NEW was created for damaged data"
  fi
  rm -rf "$C"
}

# runs.csv: a row cut short, text for a number, a run of an unknown setup, no rows at all
expect_refused short_row "sed -i '3s/,[^,]*,[^,]*,[^,]*\$//' runs.csv" \
  "{C}/runs.csv:3: 16 fields, the header has 19"
expect_refused text_mean "sed -i '2s/^\\(\\([^,]*,\\)\\{12\\}\\)[^,]*/\\1abc/' runs.csv" \
  "{C}/runs.csv:2: mean 'abc' is not a number"
expect_refused unknown_setup "sed -i '2s/^dynamic,/dinamic,/' runs.csv" \
  "{C}/runs.csv:2: setup 'dinamic' is not in {C}/setups.csv"
expect_refused header_only "sed -i '2,\$d' runs.csv" \
  "{C}/setups.csv:2: best_run 1 of setup 'dynamic' is not in {C}/runs.csv"
# a run's files: text in evaluation.csv, a generations.csv that is gone, a renamed column
expect_refused text_fitness "sed -i '4s/^\\([^,]*,[^,]*,\\)[^,]*/\\1abc/' dynamic/run_1/evaluation.csv" \
  "{C}/dynamic/run_1/evaluation.csv:4: fitness 'abc' is not a number"
expect_refused no_generations "rm fixed/run_2/generations.csv" \
  "{C}/fixed/run_2/generations.csv: cannot read (No such file or directory)"
expect_refused renamed_column "sed -i '1s/,fitness,/,fitnes,/' fixed/run_1/evaluation.csv" \
  "{C}/fixed/run_1/evaluation.csv:1: the header must be sample,seed,fitness,...,failed"

# --out into a folder that is no report: refused, untouched
mkdir -p "$TMP/mine" && echo precious >"$TMP/mine/notes.txt"
"$BIN" report "$GOOD" --out "$TMP/mine" >/dev/null 2>"$TMP/mine.err"
[ $? -eq 2 ] || fail "--out into a folder of other files did not exit 2"
[ "$(cat "$TMP/mine.err")" = "swarmsense: $TMP/mine: exists and is not a report folder (no index.html); choose another --out" ] ||
  fail "--out into a folder of other files said: $(cat "$TMP/mine.err")"
[ "$(ls -A "$TMP/mine")" = notes.txt ] || fail "--out into a folder of other files changed it"

# an internal failure (a figure that raises): one line, exit 1, the traceback in a log
cat >"$TMP/broken_python" <<'PY'
#!/bin/sh
exec /usr/bin/python3 -c '
import runpy, sys
sys.argv = sys.argv[1:]
sys.path.insert(0, sys.argv[0].rsplit("/", 1)[0])
import report_figures
def broken(*args):
    return 1 / 0
report_figures.boxplots = broken
runpy.run_path(sys.argv[0], run_name="__main__")' "$@"
PY
chmod +x "$TMP/broken_python"
listing "$GOOD" >"$TMP/good.before"
SWARMSENSE_PYTHON=$TMP/broken_python "$BIN" report "$GOOD" >/dev/null 2>"$TMP/broken.err"
RC=$?
[ "$RC" -eq 1 ] || fail "an internal failure exited with $RC, not 1: $(cat "$TMP/broken.err")"
[ "$(wc -l <"$TMP/broken.err")" -eq 1 ] || fail "an internal failure printed more than one line: $(cat "$TMP/broken.err")"
LOG=$(sed -n 's/^swarmsense: error: the report failed with an internal error (details in \(.*\))$/\1/p' "$TMP/broken.err")
[ -n "$LOG" ] || fail "an internal failure said: $(cat "$TMP/broken.err")"
grep -q '^Traceback' "$LOG" && grep -q 'ZeroDivisionError' "$LOG" || fail "$LOG lacks the traceback"
rm -f "$LOG"
listing "$GOOD" >"$TMP/good.after"
diff "$TMP/good.before" "$TMP/good.after" >/dev/null || fail "a failed report changed the earlier one"

echo "PASS report_damaged_test"
