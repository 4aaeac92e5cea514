#!/usr/bin/env bash
# A campaign re-run over damaged data stops before any work: exit 2, one line naming the file
# and line, every file as it was (log.txt included). Damage: text in a run's evaluation.csv, a
# row cut short, another run's checkpoint (valid checksum, another seed). A run stopped before
# its first checkpoint (only config.yaml left) is resumed from generation 0 and the campaign
# ends as an uninterrupted one.
#
#   bash campaign_damaged_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
# the CI campaign (seconds)
CAMPAIGN=$SRC/configs/campaigns/ci_tiny.yaml

REF=$TMP/reference
"$BIN" campaign "$CAMPAIGN" --threads 2 --out "$REF" >"$TMP/reference.log" 2>&1 ||
  fail "campaign exited with $?: $(tail -n 5 "$TMP/reference.log")"

# Damages a copy with COMMAND (run in it), re-runs the campaign into it, expects exit 2 with
# exactly MESSAGE ({C}: the copy) and every file unchanged.
expect_refused() {
  refused_on_damaged_copy "$1" "$REF" "$2" "$3" campaign "$CAMPAIGN" --threads 2 --out "{C}"
  rm -rf "$C"
}

expect_refused text_fitness "sed -i '3s/^\\([^,]*,[^,]*,\\)[^,]*/\\1abc/' dynamic/run_1/evaluation.csv" \
  "{C}/dynamic/run_1/evaluation.csv:3: fitness 'abc' is not a number"
expect_refused short_row "sed -i '5s/,[^,]*\$//' fixed/run_2/evaluation.csv" \
  "{C}/fixed/run_2/evaluation.csv:5: 9 fields, the header has 10"
expect_refused other_seed "cp fixed/run_2/checkpoint.txt fixed/run_1/checkpoint.txt" \
  "{C}/fixed/run_1/checkpoint.txt:2: checkpoint of a run with seed 2, but {C}/fixed/run_1/config.yaml has seed 1: it is not this run's checkpoint"

# a run stopped before its first checkpoint: only its config (and lock file) left
C=$TMP/stopped
cp -r "$REF" "$C"
(cd "$C/dynamic/run_2" && find . -mindepth 1 ! -name config.yaml ! -name .lock -exec rm -rf {} +)
rm -f "$C/runs.csv" "$C/setups.csv" "$C/dynamic/best_trace.csv" "$C/dynamic/best.mp4"
"$BIN" campaign "$CAMPAIGN" --threads 2 --out "$C" >"$TMP/stopped.log" 2>&1 ||
  fail "the campaign over a stopped run exited with $?: $(tail -n 3 "$TMP/stopped.log")"
grep -q '^campaign: dynamic run 2: resuming from generation 0 (stopped before its first checkpoint)$' \
  "$TMP/stopped.log" || fail "the stopped run was not resumed from generation 0"
diff <(cut -d, -f1-18 "$REF/runs.csv") <(cut -d, -f1-18 "$C/runs.csv") >/dev/null ||
  fail "runs.csv differs from the uninterrupted campaign"
for f in best.txt config.yaml evaluation.csv; do
  cmp -s "$REF/dynamic/run_2/$f" "$C/dynamic/run_2/$f" || fail "dynamic/run_2/$f differs"
done

echo "PASS campaign_damaged_test"
