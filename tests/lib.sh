# What the shell tests (tests/**/*_test.sh) share. A test sources it before anything else:
#
#   . "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
#   start_test "$@"                  # BIN, SRC, CONFIG; TMP: a new folder, removed at exit
#   "$BIN" evolve ... & PID=$!       # optional: killed at exit if still running
#   on_exit() { kill "$JOB"; }       # optional: runs at exit, before TMP is removed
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

# make_temp_dir: TMP, a new temporary folder; at exit a process PID the test left running is
# killed (kill_left_over), the test's on_exit runs (if it defines one), then TMP is removed.
# The test's exit code is kept.
make_temp_dir() {
  TMP=$(mktemp -d)
  trap _lib_exit EXIT
}
_lib_exit() {
  kill_left_over
  if declare -F on_exit >/dev/null; then on_exit; fi
  rm -rf "$TMP"
}

# start_test "$@": BIN (the swarmsense binary) and SRC (the source folder) from the test's two
# arguments (a usage line and exit 1 without them), CONFIG (experiment A's dynamic config, which
# most tests run), PID empty and TMP (make_temp_dir).
start_test() {
  BIN=${1:?usage: $TEST_NAME.sh SWARMSENSE_BINARY SOURCE_DIR}
  SRC=${2:?usage: $TEST_NAME.sh SWARMSENSE_BINARY SOURCE_DIR}
  CONFIG=$SRC/configs/foraging/dynamic.yaml
  PID=
  make_temp_dir
}

# kill_left_over: SIGKILL to process PID if it is still running (make_temp_dir's exit does it).
kill_left_over() {
  if [ -n "${PID:-}" ] && kill -0 "$PID" 2>/dev/null; then kill -9 "$PID" 2>/dev/null; fi
}

# wait_for SECONDS WHAT COMMAND...: runs COMMAND every 0.01 s until it succeeds; fails naming
# WHAT when process PID ends first or SECONDS pass.
wait_for() {
  local limit=$1 what=$2 waited=0
  shift 2
  until "$@" 2>/dev/null; do
    kill -0 "$PID" 2>/dev/null || fail "the process ended before $what"
    waited=$((waited + 1))
    [ "$waited" -lt $((limit * 100)) ] || fail "no $what after $limit s"
    sleep 0.01
  done
}

# listing DIR: every path below DIR, then every file's md5sum, sorted: equal listings, an
# unchanged folder.
listing() { (cd "$1" && find . | sort && find . -type f | sort | xargs md5sum); }

# refused_on_damaged_copy NAME FROM COMMAND MESSAGE ARGS...: copies folder FROM to C=$TMP/NAME,
# damages the copy with COMMAND (run in it), runs `$BIN ARGS...` and expects exit 2 with exactly
# "swarmsense: MESSAGE" on stderr and the copy unchanged ({C} in MESSAGE and ARGS: the copy).
refused_on_damaged_copy() {
  local name=$1 from=$2 command=$3 message=$4 arg args=()
  shift 4
  C=$TMP/$name
  for arg in "$@"; do args+=("${arg//\{C\}/$C}"); done
  cp -r "$from" "$C"
  (cd "$C" && eval "$command") || fail "$name: could not damage the copy"
  listing "$C" >"$TMP/$name.before"
  "$BIN" "${args[@]}" >"$TMP/$name.out" 2>"$TMP/$name.err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, not 2: $(cat "$TMP/$name.err")"
  [ "$(cat "$TMP/$name.err")" = "swarmsense: ${message//\{C\}/$C}" ] ||
    fail "$name: said '$(cat "$TMP/$name.err")'"
  listing "$C" >"$TMP/$name.after"
  diff "$TMP/$name.before" "$TMP/$name.after" >/dev/null || fail "$name: the copy changed"
}

# generations_done RUN: the generations RUN's checkpoint says are done ("" while there is none).
generations_done() {
  sed -n 's/^generations_done \([0-9][0-9]*\)$/\1/p' "$1/checkpoint.txt" 2>/dev/null
}

# has_generations RUN N: RUN's checkpoint says N or more generations are done.
has_generations() {
  local n
  n=$(generations_done "$1")
  [ -n "$n" ] && [ "$n" -ge "$2" ]
}

# kill9 WHAT: SIGKILL to process PID, reaped (its status must be 137: killed by it); PID cleared.
kill9() {
  kill -9 "$PID"
  wait "$PID" 2>/dev/null
  [ $? -eq 137 ] || fail "$1 was not killed by SIGKILL"
  PID=
}

# mpi_rank_pid PATTERN RANK: the pid of MPI rank RANK among the processes whose command line
# holds PATTERN (Open MPI sets OMPI_COMM_WORLD_RANK in each rank's environment); "" if none.
mpi_rank_pid() {
  local p
  for p in $(pgrep -f -- "$1"); do
    tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2" &&
      { echo "$p"; return; }
  done
}

# local_mpi: Open MPI allowed to run as root (CI does) and on the loopback interface only.
local_mpi() {
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo
}
