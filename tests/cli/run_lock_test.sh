#!/usr/bin/env bash
# A run folder and a campaign folder are locked for the life of the process working in them:
# a second evolve, evolve --resume, evaluate or transfer on the folder exits 2 naming the
# holder (pid, host, start, command) and changes nothing; a lock left by kill -9 does not block
# the next run; of two evolve started together into one --out, exactly one runs and the run's
# config.yaml is its own.
#
#   bash run_lock_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
TINY=(--population 6 --samples 1 --steps 20 --threads 1)

on_fail() { show_tails 5 "$TMP"/*.log; }

# Waits until DIR/.lock names process PID (the holder has taken the lock).
wait_for_lock() { wait_for 60 "$1/.lock naming $2" grep -qx "pid $2" "$1/.lock"; }
# Waits until RUN's checkpoint shows at least one generation done.
wait_for_generation() { wait_for 60 "a generation done in $1" has_generations "$1" 1; }
# Runs swarmsense ARGS..., expects exit 2 and the message naming holder PID for DIR.
expect_locked() {
  local dir=$1 pid=$2 name=$3
  shift 3
  "$BIN" "$@" >"$TMP/$name.out" 2>"$TMP/$name.log"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name while $dir is locked exited with $rc, not 2"
  local want="swarmsense: $dir: in use by another swarmsense process (pid $pid on host $(hostname) since "
  [ "$(head -c ${#want} "$TMP/$name.log")" = "$want" ] ||
    fail "$name: unexpected message: $(cat "$TMP/$name.log")"
  grep -q "$BIN evolve .*--out $dir); wait until it ends or stop it, then try again$" "$TMP/$name.log" ||
    fail "$name: the message does not name the holder's command: $(cat "$TMP/$name.log")"
  [ "$(wc -l <"$TMP/$name.log")" -eq 1 ] || fail "$name: more than one line: $(cat "$TMP/$name.log")"
}
# what a refused process could have changed in a run that goes on: its top-level files, config
snapshot() { (cd "$1" && ls -A | grep -v '\.tmp$'; md5sum config.yaml); }

# --- 1. a long run holds its folder; everyone else is told who ---------------------------------
RUN=$TMP/run
"$BIN" evolve "$CONFIG" "${TINY[@]}" --generations 100000 --seed 1 --out "$RUN" >"$TMP/holder.log" 2>&1 &
PID=$!
wait_for_lock "$RUN" "$PID"
wait_for_generation "$RUN"
grep -q '^seed: 1$' "$RUN/config.yaml" || fail "the holder's config.yaml lacks seed 1"
snapshot "$RUN" >"$TMP/before.md5"
expect_locked "$RUN" "$PID" second_evolve evolve "$CONFIG" "${TINY[@]}" --generations 2 --seed 2 --out "$RUN"
expect_locked "$RUN" "$PID" second_resume evolve --resume "$RUN"
expect_locked "$RUN" "$PID" evaluate evaluate "$RUN" --samples 1
expect_locked "$RUN" "$PID" transfer transfer "$RUN" --to wheeled --samples 1
snapshot "$RUN" >"$TMP/after.md5"
diff "$TMP/before.md5" "$TMP/after.md5" >/dev/null || fail "a refused process changed the run folder"
grep -q '^seed: 1$' "$RUN/config.yaml" || fail "config.yaml no longer records the holder's seed"
[ -e "$RUN/evaluation.csv" ] && fail "evaluate wrote into a locked run"
# evaluate into a file elsewhere reads the run without its lock
"$BIN" evaluate "$RUN" --samples 1 --out "$TMP/elsewhere.csv" >"$TMP/elsewhere.log" 2>&1 ||
  fail "evaluate --out elsewhere on a running run exited with $?"

# --- 2. kill -9: the lock file stays, the lock does not ---------------------------------------
kill -9 "$PID"
wait "$PID" 2>/dev/null
grep -qx "pid $PID" "$RUN/.lock" || fail "the killed holder's lock file lost its text"
"$BIN" evolve --resume "$RUN" >"$TMP/after_kill.log" 2>&1 &
PID=$!
wait_for_lock "$RUN" "$PID"
kill -9 "$PID"
wait "$PID" 2>/dev/null
PID=

# --- 3. two evolve started together into one --out: one runs, one is refused -------------------
for k in 1 2 3 4 5 6 7 8; do
  OUT=$TMP/race_$k
  "$BIN" evolve "$CONFIG" "${TINY[@]}" --generations 2 --seed 11 --out "$OUT" >"$TMP/race_a.log" 2>&1 &
  A=$!
  "$BIN" evolve "$CONFIG" "${TINY[@]}" --generations 2 --seed 22 --out "$OUT" >"$TMP/race_b.log" 2>&1 &
  B=$!
  wait "$A"; RA=$?
  wait "$B"; RB=$?
  case "$RA$RB" in
    02) SEED=11; LOSER=$TMP/race_b.log ;;
    20) SEED=22; LOSER=$TMP/race_a.log ;;
    *) fail "race $k: exit codes $RA and $RB (want one 0 and one 2)" ;;
  esac
  grep -q "^seed: $SEED$" "$OUT/config.yaml" || fail "race $k: config.yaml is not the survivor's (seed $SEED)"
  grep -q "seed $SEED," "$OUT/log.txt" || fail "race $k: log.txt is not the survivor's"
  grep -Eq "in use by another swarmsense process|output folder already exists and is not empty" "$LOSER" ||
    fail "race $k: the refused run said: $(cat "$LOSER")"
  grep -q '^generations_done 2$' "$OUT/checkpoint.txt" || fail "race $k: the survivor did not finish"
done

# --- 4. a campaign holds its folder ----------------------------------------------------------
sed 's/evolution.generations: 3/evolution.generations: 100000/' \
  "$SRC/configs/campaigns/ci_tiny.yaml" >"$TMP/long.yaml"
CAMPAIGN=$TMP/campaign
"$BIN" campaign "$TMP/long.yaml" --threads 1 --out "$CAMPAIGN" >"$TMP/campaign.log" 2>&1 &
PID=$!
wait_for_lock "$CAMPAIGN" "$PID"
"$BIN" campaign "$TMP/long.yaml" --threads 1 --out "$CAMPAIGN" >"$TMP/campaign2.log" 2>&1
RC=$?
[ "$RC" -eq 2 ] || fail "a second campaign into a running one exited with $RC"
grep -q "^swarmsense: $CAMPAIGN: in use by another swarmsense process (pid $PID on host " \
  "$TMP/campaign2.log" || fail "unexpected message: $(cat "$TMP/campaign2.log")"
kill -9 "$PID"
wait "$PID" 2>/dev/null
"$BIN" campaign "$TMP/long.yaml" --threads 1 --out "$CAMPAIGN" >"$TMP/campaign3.log" 2>&1 &
PID=$!
wait_for_lock "$CAMPAIGN" "$PID"
kill -9 "$PID"
wait "$PID" 2>/dev/null
PID=

echo "PASS run_lock_test"
