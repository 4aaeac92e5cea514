#!/usr/bin/env bash
# replay --record where the file cannot be written, and what recordings leave behind:
#   1. a full disk (a 1 MiB tmpfs, filled to 0, 16 and 100 KiB free; the recording is about
#      170 KiB) and a file size limit (ulimit -f 100, SIGXFSZ ignored, which works without root):
#      exit 1 with the system's reason, no crash, nothing left on the disk;
#   2. a kill -9 mid-recording leaves nothing, and the FILE.h5.part-PID an older binary's kill
#      -9 left is removed by the next good recording of FILE.h5;
#   3. --trace F --record F is refused (exit 2) before any work, F untouched.
#
#   bash record_disk_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
MNT=$TMP/mnt
on_exit() { mountpoint -q "$MNT" && umount "$MNT"; }

# a tiny run of 1,000-step trials
"$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --population 6 --generations 1 --samples 1 \
  --steps 1000 --threads 1 --out "$TMP/run" >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?"

# $1 file, $2 the reason: replay --record exits 1, names the file and the reason, leaves no file
expect_refused_write() {
  local file=$1 reason=$2 code
  "$BIN" replay "$TMP/run" --record "$file" >"$TMP/out.log" 2>"$TMP/err.log"
  code=$?
  [ "$code" -eq 1 ] || fail "replay --record $file exited with $code, expected 1: $(cat "$TMP/err.log")"
  grep -q "^swarmsense: error: $file: .*($reason)$" "$TMP/err.log" ||
    fail "the error does not name $file and '$reason': $(cat "$TMP/err.log")"
  [ -z "$(find "$(dirname "$file")" -name "$(basename "$file")*" -print -quit)" ] ||
    fail "left behind: $(find "$(dirname "$file")" -name "$(basename "$file")*")"
}

# --- 1. a full disk, a file size limit ---------------------------------------------------------
mkdir -p "$MNT"
if mount -t tmpfs -o size=1024k tmpfs "$MNT" 2>/dev/null; then
  for free in 0 16 100; do
    rm -f "$MNT/filler"
    dd if=/dev/zero of="$MNT/filler" bs=1k count=$((1024 - free)) 2>/dev/null
    [ "$(df -k --output=avail "$MNT" | tail -n 1 | tr -d ' ')" -eq "$free" ] || fail "the tmpfs has not $free KiB free"
    expect_refused_write "$MNT/r.h5" "No space left on device"
  done
  umount "$MNT"
else
  echo "note: cannot mount a tmpfs here (not root?): the full disk is tried through ulimit -f only"
fi
(
  trap '' XFSZ
  ulimit -f 100
  expect_refused_write "$TMP/limited.h5" "File too large"
) || exit 1

# --- 2. kill -9 mid-recording; an older binary's leftover ---------------------------------------
dead=$(sh -c 'echo $$')  # a pid whose process has ended
head -c 1000000 /dev/zero >"$TMP/k.h5.part-$dead"
# a trial of 50,000 steps, so that 0.2 s is mid-recording on any machine (the 1,000-step one can
# be done by then: a finished k.h5 is not a leftover)
sed 's/^  steps: .*/  steps: 50000/' "$TMP/run/config.yaml" >"$TMP/long.yaml"
"$BIN" replay "$TMP/run" --config "$TMP/long.yaml" --record "$TMP/k.h5" >/dev/null 2>&1 &
PID=$!
sleep 0.2
kill -9 "$PID" 2>/dev/null
wait "$PID" 2>/dev/null
PID=
[ -z "$(find "$TMP" -maxdepth 1 -name 'k.h5*' ! -name "k.h5.part-$dead" -print -quit)" ] ||
  fail "a killed recording left: $(find "$TMP" -maxdepth 1 -name 'k.h5*')"
"$BIN" replay "$TMP/run" --record "$TMP/k.h5" >"$TMP/good.log" 2>&1 || fail "the good recording exited with $?"
[ -s "$TMP/k.h5" ] || fail "no k.h5"
[ "$(cd "$TMP" && ls -d k.h5*)" = "k.h5" ] || fail "beside k.h5: $(cd "$TMP" && ls -d k.h5*)"

# --- 3. the trace and the record in one file ----------------------------------------------------
echo "keep" >"$TMP/t.csv"
for record in "$TMP/t.csv" "$TMP/./t.csv"; do
  "$BIN" replay "$TMP/run" --trace "$TMP/t.csv" --record "$record" >"$TMP/out.log" 2>"$TMP/err.log"
  code=$?
  [ "$code" -eq 2 ] || fail "--trace F --record F exited with $code, expected 2"
  grep -q "^swarmsense: --trace $TMP/t.csv and --record $record name the same file" "$TMP/err.log" ||
    fail "unexpected message: $(cat "$TMP/err.log")"
  [ "$(cat "$TMP/t.csv")" = keep ] || fail "F was changed"
done
echo "ok: full disk, size limit, kill -9 leftovers and --trace F --record F"
