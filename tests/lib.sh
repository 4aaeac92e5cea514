# What the shell tests (tests/**/*_test.sh) share. A test sources it before anything else:
#
#   . "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
#   make_temp_dir                    # TMP: a new folder, removed when the test exits
#   on_exit() { kill "$PID"; }       # optional: runs at exit, before TMP is removed
#   on_fail() { show_tails 20 "$TMP"/*.log; }  # optional: runs after fail's message
#   ... || fail "evolve exited with $?"
#
# TEST_NAME is the script's file name without `.sh` (kill_resume_test), as fail prints it.

TEST_NAME=$(basename "$0" .sh)

# fail MESSAGE...: "FAIL (TEST_NAME): MESSAGE" on stderr, then the test's on_fail if it
# defines one, then exit 1.
fail() {
  echo "FAIL ($TEST_NAME): $*" >&2
  if declare -F on_fail >/dev/null; then on_fail; fi
  exit 1
}

# show_tails N FILE...: for each FILE that exists, "--- FILE" and its last N lines (all of
# them when N is 0) on stderr.
show_tails() {
  local lines=$1 f
  shift
  for f in "$@"; do
    [ -f "$f" ] || continue
    echo "--- $f" >&2
    if [ "$lines" -eq 0 ]; then cat "$f" >&2; else tail -n "$lines" "$f" >&2; fi
  done
}

# make_temp_dir: TMP, a new temporary folder; at exit the test's on_exit runs (if it defines
# one), then TMP is removed. The test's exit code is kept.
make_temp_dir() {
  TMP=$(mktemp -d)
  trap _lib_exit EXIT
}
_lib_exit() {
  if declare -F on_exit >/dev/null; then on_exit; fi
  rm -rf "$TMP"
}
