#!/usr/bin/env bash
# A run folder the user may not read, or may not reach (a folder on its path without search
# permission): exit 2 and a sentence naming the folder, not a filesystem error. As root (who
# reads anything) the commands run as nobody (setpriv); skipped when neither works.
#
#   bash unreadable_run_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
BIN=$(readlink -f "$BIN")
on_exit() { chmod -R u+rwx "$TMP" 2>/dev/null; }
chmod 755 "$TMP"
AS=()
if [ "$(id -u)" -eq 0 ]; then
  command -v setpriv >/dev/null || { echo "SKIP: root without setpriv"; exit 0; }
  AS=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  "${AS[@]}" "$BIN" --version >/dev/null 2>&1 || { echo "SKIP: nobody cannot run $BIN"; exit 0; }
fi

"$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --population 6 --generations 1 --samples 1 \
  --steps 20 --threads 1 --out "$TMP/outer/run" >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?"
chmod -R a+rX "$TMP/outer"

# $1 expected message: `evaluate` exits 2 with exactly it
expect() {
  "${AS[@]}" "$BIN" evaluate "$TMP/outer/run" --samples 1 >/dev/null 2>"$TMP/err.log"
  local code=$?
  [ "$code" -eq 2 ] || fail "exit code $code, not 2: $(cat "$TMP/err.log")"
  [ "$(cat "$TMP/err.log")" = "$1" ] || fail "stderr: '$(cat "$TMP/err.log")', expected '$1'"
}
chmod 000 "$TMP/outer/run"
expect "swarmsense: $TMP/outer/run: cannot read the run folder (Permission denied); check its permissions"
chmod 755 "$TMP/outer/run"
chmod 000 "$TMP/outer"
expect "swarmsense: $TMP/outer/run: cannot reach the run folder (Permission denied); check the permissions of the folders on its path"
echo "unreadable_run_test: ok"
