#!/usr/bin/env bash
# kill -9 an evolution twice and resume it each time: the result must be the files of an
# uninterrupted run of the same command (the `seconds` column of generations.csv aside).
# Then: resuming a finished run is a no-op that exits 0 and keeps every file; a run killed
# before its first checkpoint (only config.yaml and the lock file left) resumes from
# generation 0 to the same files.
#
#   bash kill_resume_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
GENERATIONS=6
# 1,500-step trials: a generation takes about 0.2 s, long enough for the kills to land in a run
FLAGS=(--population 20 --generations "$GENERATIONS" --samples 2 --steps 1500 --threads 2)

on_fail() { show_tails 0 "$TMP"/*.log; }

# Waits until RUN's checkpoint shows >= N generations done while PID runs, then kill -9s it
# and checks it is gone and the run is unfinished.
kill_after() {
  local run=$1 want=$2 pid=$PID n
  wait_for 120 "$want generations done" has_generations "$run" "$want"
  kill9 evolve
  if kill -0 "$pid" 2>/dev/null; then fail "process $pid still alive after kill -9"; fi
  if ps -p "$pid" >/dev/null 2>&1; then fail "process $pid still listed after kill -9"; fi
  n=$(generations_done "$run")
  [ -n "$n" ] || fail "no readable checkpoint after kill -9"
  [ "$n" -lt "$GENERATIONS" ] || fail "the run finished before kill -9 (make it bigger)"
  echo "killed $run with $n of $GENERATIONS generations done"
}

KILLED=$TMP/killed
REFERENCE=$TMP/reference

# 1. start, kill -9 after >= 2 generations
"$BIN" evolve "$CONFIG" "${FLAGS[@]}" --out "$KILLED" >"$TMP/start.log" 2>&1 &
PID=$!
kill_after "$KILLED" 2

# 2. resume, kill -9 again after >= 4 generations
"$BIN" evolve --resume "$KILLED" >"$TMP/resume1.log" 2>&1 &
PID=$!
kill_after "$KILLED" 4

# 3. resume to the end
"$BIN" evolve --resume "$KILLED" >"$TMP/resume2.log" 2>&1 || fail "final resume exited with $?"
[ "$(generations_done "$KILLED")" = "$GENERATIONS" ] ||
  fail "resumed run has $(generations_done "$KILLED") generations, not $GENERATIONS"
grep -q "^run $KILLED: $GENERATIONS generations" "$TMP/resume2.log" ||
  fail "resume did not report $GENERATIONS generations"

# 4. the uninterrupted reference
"$BIN" evolve "$CONFIG" "${FLAGS[@]}" --out "$REFERENCE" >"$TMP/reference.log" 2>&1 ||
  fail "reference run exited with $?"

# 5. same results
[ "$(wc -l <"$KILLED/generations.csv")" -eq $((GENERATIONS + 1)) ] ||
  fail "generations.csv of the resumed run has $(wc -l <"$KILLED/generations.csv") lines"
cut -d, -f1-7 "$KILLED/generations.csv" >"$TMP/killed.csv"
cut -d, -f1-7 "$REFERENCE/generations.csv" >"$TMP/reference.csv"
diff "$TMP/killed.csv" "$TMP/reference.csv" >"$TMP/csv.diff" ||
  fail "generations.csv differs from the uninterrupted run: $(cat "$TMP/csv.diff")"
diff "$KILLED/best.txt" "$REFERENCE/best.txt" >/dev/null ||
  fail "best.txt differs from the uninterrupted run"
diff -r "$KILLED/genomes" "$REFERENCE/genomes" >/dev/null ||
  fail "genomes/ differs from the uninterrupted run"
diff "$KILLED/config.yaml" "$REFERENCE/config.yaml" >/dev/null ||
  fail "config.yaml differs from the uninterrupted run"
# the checkpoints agree except for the seconds in the history lines (7th field)
strip_seconds() { awk '/^history /{h=$2; print; next} h>0 {$7="S"; h--} {print}' "$1" | grep -v '^checksum '; }
diff <(strip_seconds "$KILLED/checkpoint.txt") <(strip_seconds "$REFERENCE/checkpoint.txt") \
  >/dev/null || fail "checkpoint.txt differs from the uninterrupted run (seconds aside)"
LEFT=$(find "$KILLED" -name '*.tmp')
[ -z "$LEFT" ] || fail "temporary files left behind: $LEFT"

# 6. resuming a finished run: exit 0, nothing changes
snapshot() { (cd "$1" && find . -type f ! -name log.txt | sort | xargs md5sum); }
snapshot "$REFERENCE" >"$TMP/before.md5"
"$BIN" evolve --resume "$REFERENCE" >"$TMP/noop.log" 2>&1 || fail "resuming a finished run exited with $?"
snapshot "$REFERENCE" >"$TMP/after.md5"
diff "$TMP/before.md5" "$TMP/after.md5" >/dev/null || fail "resuming a finished run changed files"
grep -q '^gen ' "$TMP/noop.log" && fail "resuming a finished run ran generations again"
grep -q "^run $REFERENCE: $GENERATIONS generations" "$TMP/noop.log" ||
  fail "resuming a finished run did not report $GENERATIONS generations"

# 7. killed before its first checkpoint: config.yaml (written first) and the lock file only
EARLY=$TMP/early
mkdir "$EARLY"
cp "$REFERENCE/config.yaml" "$REFERENCE/.lock" "$EARLY/"
"$BIN" evolve --resume "$EARLY" >"$TMP/early.log" 2>&1 || fail "resuming a run with no checkpoint exited with $?"
grep -q 'resumed a run stopped before its first checkpoint: from generation 0' "$EARLY/log.txt" ||
  fail "log.txt does not say the run started from generation 0"
diff <(cut -d, -f1-7 "$EARLY/generations.csv") "$TMP/reference.csv" >/dev/null ||
  fail "generations.csv of the early-killed run differs from the uninterrupted run"
diff -r "$EARLY/genomes" "$REFERENCE/genomes" >/dev/null || fail "genomes/ of the early-killed run differs"
cmp -s "$EARLY/best.txt" "$REFERENCE/best.txt" || fail "best.txt of the early-killed run differs"

echo "PASS kill_resume_test"
