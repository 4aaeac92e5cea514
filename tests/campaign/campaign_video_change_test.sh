#!/usr/bin/env bash
# A campaign's folder and changes to its file: a changed video: (how the best runs are shown)
# is taken in, the videos are made again at the new size and every run is kept byte for byte;
# a change to what the runs are (an override) is refused (exit 2) naming the key; a video size
# the renderer cannot make is refused before the first run, with no folder made.
#
#   bash campaign_video_change_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
on_fail() { show_tails 10 "$TMP"/*.log; }

# $1 the video: line; writes the tiny campaign file (tests/campaign/tiny_campaign.yaml), 2 runs
campaign_file() {
  sed -e 's/^runs: 1$/runs: 2/' -e "s/^video: .*/$1/" "$SRC/tests/campaign/tiny_campaign.yaml" >"$TMP/c.yaml"
}
OUT=$TMP/out
# the run folders' files, with their checksums (log.txt aside)
runs_md5() { (cd "$OUT/dynamic" && find run_* -type f ! -name log.txt ! -name '.lock' | sort | xargs md5sum); }

# --- 1. the campaign at 64x48 --------------------------------------------------------------------
campaign_file "video: {seconds: 1, speed: 10, size: 64x48, fps: 5}"
"$BIN" campaign "$TMP/c.yaml" --threads 1 --out "$OUT" >"$TMP/first.log" 2>&1 || fail "the campaign exited with $?"
[ -s "$OUT/dynamic/best.mp4" ] || fail "no best.mp4"
cp "$OUT/dynamic/best.mp4" "$TMP/small.mp4"
runs_md5 >"$TMP/runs_before.md5"

# --- 2. video: changed: taken in, the video made again, the runs kept ------------------------------
campaign_file "video: {seconds: 1, speed: 10, size: 96x64, fps: 5}"
"$BIN" campaign "$TMP/c.yaml" --threads 1 --out "$OUT" >"$TMP/second.log" 2>&1 ||
  fail "the campaign with a new video size exited with $?"
grep -q 'size: 96x64' "$OUT/campaign.yaml" || fail "campaign.yaml does not record the new size"
[ -s "$OUT/dynamic/best.mp4" ] || fail "no best.mp4 after the change"
cmp -s "$TMP/small.mp4" "$OUT/dynamic/best.mp4" && fail "best.mp4 was not made again"
runs_md5 | diff "$TMP/runs_before.md5" - >/dev/null || fail "a run's files changed: $(runs_md5 | diff "$TMP/runs_before.md5" -)"
grep -q 'video: changed in .*every run is kept' "$OUT/log.txt" || fail "log.txt does not say the video changed"
grep -q 'evolving\|generation 1 ' "$TMP/second.log" && fail "a run evolved again: $(cat "$TMP/second.log")"

# --- 3. what the runs are changed: refused, naming the key ------------------------------------------
sed 's/evolution.generations: 2/evolution.generations: 3/' "$TMP/c.yaml" >"$TMP/other.yaml"
"$BIN" campaign "$TMP/other.yaml" --threads 1 --out "$OUT" >"$TMP/other.log" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "a changed override exited with $code, expected 2"
grep -q "^swarmsense: $OUT: holds another campaign (its campaign.yaml differs from $TMP/other.yaml in overrides; only video: may change" "$TMP/other.log" ||
  fail "unexpected message: $(cat "$TMP/other.log")"

# --- 4. a size the renderer cannot make: refused before the first run -------------------------------
campaign_file "video: {seconds: 1, speed: 10, size: 7680x4320, fps: 5}"
"$BIN" campaign "$TMP/c.yaml" --threads 1 --out "$TMP/big" >"$TMP/big.log" 2>&1
code=$?
[ "$code" -eq 2 ] || fail "video size 7680x4320 exited with $code, expected 2"
grep -q "c.yaml:15: video.size: must be WIDTHxHEIGHT, both even and in 16..4096" "$TMP/big.log" ||
  fail "unexpected message: $(cat "$TMP/big.log")"
[ ! -e "$TMP/big" ] || fail "the refused campaign made its folder"
echo "ok: video change taken in, runs kept; other changes and impossible sizes refused"
