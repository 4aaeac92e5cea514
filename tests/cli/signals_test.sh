#!/usr/bin/env bash
# SIGINT and SIGTERM stop evolve and campaign between trials: exit 130 / 143, one line on
# stderr with the exact command that resumes, the same line in the log, the last complete
# checkpoint intact and no temporary file left; resuming ends with the files of an
# uninterrupted run.
#
#   bash signals_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u
set -m  # background jobs of their own, which do not ignore SIGINT

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
# 1,500-step trials: each generation long enough for a signal to land inside the run
FLAGS=(--population 10 --samples 2 --steps 1500 --threads 2)

on_fail() { show_tails 5 "$TMP"/*.err; }

# Waits until RUN's checkpoint shows at least N generations done while PID runs.
wait_for_generations() { wait_for 60 "$2 generations in $1" has_generations "$1" "$2"; }
# Sends SIGNAL to PID, expects exit code RC, and sets ERR_LINE to its one line of stderr.
stop_with() {
  local signal=$1 rc=$2 err=$3
  kill "-$signal" "$PID"
  wait "$PID"
  local got=$?
  PID=
  [ "$got" -eq "$rc" ] || fail "SIG$signal: exit code $got, not $rc"
  [ "$(wc -l <"$err")" -eq 1 ] || fail "SIG$signal: not one line on stderr: $(cat "$err")"
  ERR_LINE=$(cat "$err")
}
# The run folder is whole: a checkpoint that says N, generations.csv with N rows, no *.tmp.
expect_intact() {
  local run=$1 n=$2
  [ "$(generations_done "$run")" = "$n" ] || fail "$run: checkpoint says $(generations_done "$run"), not $n"
  [ "$(wc -l <"$run/generations.csv")" -eq $((n + 1)) ] || fail "$run: generations.csv is not $n rows"
  [ -z "$(find "$run" -name '*.tmp')" ] || fail "$run: temporary files left: $(find "$run" -name '*.tmp')"
}

# --- 1. SIGINT during evolve, SIGTERM during its resume, then to the end ------------------------
RUN=$TMP/run
"$BIN" evolve "$CONFIG" "${FLAGS[@]}" --generations 20 --out "$RUN" >/dev/null 2>"$TMP/int.err" &
PID=$!
wait_for_generations "$RUN" 1
stop_with INT 130 "$TMP/int.err"
N=$(generations_done "$RUN")
WANT="swarmsense: interrupted by SIGINT with $N of 20 generations done; resume with \`swarmsense evolve --resume $RUN\`"
[ "$ERR_LINE" = "$WANT" ] || fail "SIGINT said: $ERR_LINE"
[ "$(tail -n 1 "$RUN/log.txt" | cut -c 22-)" = "${WANT#swarmsense: }" ] ||
  fail "log.txt does not end with the message: $(tail -n 1 "$RUN/log.txt")"
expect_intact "$RUN" "$N"

"$BIN" evolve --resume "$RUN" >/dev/null 2>"$TMP/term.err" &
PID=$!
wait_for_generations "$RUN" $((N + 1))
stop_with TERM 143 "$TMP/term.err"
M=$(generations_done "$RUN")
[ "$ERR_LINE" = "swarmsense: interrupted by SIGTERM with $M of 20 generations done; resume with \`swarmsense evolve --resume $RUN\`" ] ||
  fail "SIGTERM said: $ERR_LINE"
grep -q "resumed after generation $N$" "$RUN/log.txt" || fail "log.txt lacks the resume after $N"
expect_intact "$RUN" "$M"

# the same run uninterrupted: the same files (the seconds column and log.txt aside)
"$BIN" evolve --resume "$RUN" >/dev/null 2>"$TMP/final.err" || fail "the final resume exited with $?"
"$BIN" evolve "$CONFIG" "${FLAGS[@]}" --generations 20 --out "$TMP/reference" >/dev/null 2>&1 ||
  fail "the reference run exited with $?"
diff <(cut -d, -f1-7 "$RUN/generations.csv") <(cut -d, -f1-7 "$TMP/reference/generations.csv") \
  >/dev/null || fail "generations.csv differs from the uninterrupted run"
for f in best.txt config.yaml; do cmp -s "$RUN/$f" "$TMP/reference/$f" || fail "$f differs"; done
diff -r "$RUN/genomes" "$TMP/reference/genomes" >/dev/null || fail "genomes/ differs"

# --- 2. SIGINT during a campaign ---------------------------------------------------------------
sed 's/evolution.generations: 3/evolution.generations: 1000/' \
  "$SRC/configs/campaigns/ci_tiny.yaml" >"$TMP/long.yaml"
CAMPAIGN=$TMP/campaign
"$BIN" campaign "$TMP/long.yaml" --threads 1 --out "$CAMPAIGN" >/dev/null 2>"$TMP/campaign.err" &
PID=$!
wait_for_generations "$CAMPAIGN/dynamic/run_1" 1
stop_with INT 130 "$TMP/campaign.err"
WANT="swarmsense: interrupted by SIGINT; the campaign keeps everything finished: resume it with \`swarmsense campaign $TMP/long.yaml --threads 1 --out $CAMPAIGN\`"
[ "$ERR_LINE" = "$WANT" ] || fail "the campaign said: $ERR_LINE"
[ "$(tail -n 1 "$CAMPAIGN/log.txt" | cut -c 22-)" = "${WANT#swarmsense: }" ] ||
  fail "the campaign's log.txt does not end with the message: $(tail -n 1 "$CAMPAIGN/log.txt")"
N=$(generations_done "$CAMPAIGN/dynamic/run_1")
expect_intact "$CAMPAIGN/dynamic/run_1" "$N"
grep -q "interrupted by SIGINT with $N of 1000 generations done" "$CAMPAIGN/dynamic/run_1/log.txt" ||
  fail "the run's log.txt lacks the interruption"
[ -e "$CAMPAIGN/runs.csv" ] && fail "an interrupted campaign wrote runs.csv"

echo "PASS signals_test"
