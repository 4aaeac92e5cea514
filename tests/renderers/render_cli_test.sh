#!/usr/bin/env bash
# render and snapshot through the binary on a tiny run: an MP4 ffprobe reads back with the
# frames, size and duration asked, PNG stills at the asked steps, the replayed trial's seed
# and fitness, and bad input (unknown encoder, unwritable path, bad size, unknown flag) as
# exit code 2 with a message and no file where the output should be.
#
#   bash render_cli_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"

RUN=$TMP/run
"$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --population 6 --generations 1 --samples 1 \
  --steps 60 --threads 2 --out "$RUN" >"$TMP/evolve.log" 2>&1 ||
  fail "evolve exited with $?: $(cat "$TMP/evolve.log")"

# --- render: a 6 s trial at 2x and 10 fps is 30 frames, 3 s -----------------------------------
"$BIN" render "$RUN" --sample 1 --speed 2 --fps 10 --size 160x120 -o "$TMP/trial.mp4" \
  </dev/null >"$TMP/render.log" 2>&1 || fail "render exited with $?: $(cat "$TMP/render.log")"
[ -s "$TMP/trial.mp4" ] || fail "no trial.mp4"
PROBE=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries \
  stream=codec_name,pix_fmt,width,height,nb_read_frames -show_entries format=duration \
  -of default=nw=1 "$TMP/trial.mp4")
for want in codec_name=h264 pix_fmt=yuv420p width=160 height=120 nb_read_frames=30 \
  duration=3.000000; do
  grep -qx "$want" <<<"$PROBE" || fail "ffprobe lacks $want: $PROBE"
done
# the trial is replay's sample 1: the same result line (seed, fitness, every term)
"$BIN" replay "$RUN" --sample 1 >"$TMP/replay.log" 2>&1 || fail "replay exited with $?"
[ "$(grep '^seed ' "$TMP/render.log")" = "$(head -n 1 "$TMP/replay.log")" ] ||
  fail "render ran another trial: '$(grep '^seed ' "$TMP/render.log")' vs '$(head -n 1 "$TMP/replay.log")'"
# progress: what it renders first, then frame counts (every 3 s), the last one all 30 frames
[ "$(head -n 1 "$TMP/render.log")" = "rendering $TMP/trial.mp4: 160x120 at 10 fps, 2x" ] ||
  fail "render's first line: $(head -n 1 "$TMP/render.log")"
grep -q '^frames 30 of 30 (100%), [0-9]* s so far, about 0 s left$' "$TMP/render.log" ||
  fail "render's progress lacks its last frame: $(cat "$TMP/render.log")"
ls "$TMP" | grep -q part && fail "a temporary file was left: $(ls "$TMP")"
# the same trial gives the same video, byte for byte, with its index first (+faststart)
"$BIN" render "$RUN" --sample 1 --speed 2 --fps 10 --size 160x120 -o "$TMP/again.mp4" \
  </dev/null >/dev/null 2>&1 || fail "second render failed"
cmp -s "$TMP/trial.mp4" "$TMP/again.mp4" || fail "two renders of one trial differ"
MOOV=$(grep -abo moov "$TMP/trial.mp4" | head -n 1 | cut -d: -f1)
MDAT=$(grep -abo mdat "$TMP/trial.mp4" | head -n 1 | cut -d: -f1)
[ -n "$MOOV" ] && [ -n "$MDAT" ] && [ "$MOOV" -lt "$MDAT" ] || fail "moov ($MOOV) is not before mdat ($MDAT)"

# --- render without --speed: the 300 s trial of dynamic.yaml at 5x (300 / 60 s = 5, one of 1,
# 2, 5, 10, ...) is a 60 s video; its first 130 s at 5x too (130 / 60 = 2.2 -> 5): 26 s ---------
"$BIN" render "$RUN" --config "$SRC/configs/foraging/dynamic.yaml" --fps 5 --size 160x120 \
  -o "$TMP/default.mp4" </dev/null >"$TMP/default.log" 2>&1 ||
  fail "render without --speed exited with $?: $(cat "$TMP/default.log")"
grep -q "(60.00 s), 299.0 s simulated at 5x" "$TMP/default.log" || fail "default speed: $(tail -1 "$TMP/default.log")"
ffprobe -v error -show_entries format=duration -of default=nw=1 "$TMP/default.mp4" |
  grep -qx "duration=60.000000" || fail "the default-speed video is not 60 s long"
# a line at least every 3 s: a render of T s shows at least floor(T / 3) + 1 of them (the last
# one included), each with more frames than the one before
TOOK=$(sed -n 's/^frames 300 of 300 (100%), \([0-9]*\) s so far.*/\1/p' "$TMP/default.log")
[ -n "$TOOK" ] || fail "no last progress line: $(cat "$TMP/default.log")"
LINES=$(grep -c '^frames ' "$TMP/default.log")
[ "$LINES" -ge $((TOOK / 3)) ] || fail "$LINES progress lines in $TOOK s: $(cat "$TMP/default.log")"
grep '^frames ' "$TMP/default.log" | awk '{ if ($2 <= last) exit 1; last = $2 }' ||
  fail "progress lines do not count up: $(grep '^frames ' "$TMP/default.log")"
"$BIN" render "$RUN" --config "$SRC/configs/foraging/dynamic.yaml" --seconds 130 --fps 5 \
  --size 160x120 -o "$TMP/first.mp4" </dev/null >"$TMP/first.log" 2>&1 || fail "render --seconds 130 failed"
grep -q "(26.00 s), 129.0 s simulated at 5x" "$TMP/first.log" || fail "--seconds 130: $(tail -1 "$TMP/first.log")"

# --- render without --size: 720 px tall and as wide as the scene's frame plus the two
# annotation bands (experiment A's arena is square: 720 + 2 x 0.32 x 720 = 1180.8 -> 1180) ------
"$BIN" render "$RUN" --seconds 1 --fps 2 -o "$TMP/auto.mp4" </dev/null >"$TMP/auto.log" 2>&1 ||
  fail "render without --size exited with $?: $(cat "$TMP/auto.log")"
ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 "$TMP/auto.mp4" |
  grep -qx "1180,720" || fail "auto size: $(tail -1 "$TMP/auto.log")"

# --- snapshot ---------------------------------------------------------------------------------
"$BIN" snapshot "$RUN" --sample 1 --at 40,5,20 --size 160x120 --trails off -o "$TMP/frames" \
  >"$TMP/snapshot.log" 2>&1 || fail "snapshot exited with $?: $(cat "$TMP/snapshot.log")"
for step in 000005 000020 000040; do
  FILE=$TMP/frames/step_$step.png
  [ "$(head -c 4 "$FILE" | tail -c 3)" = "PNG" ] || fail "$FILE is not a PNG"
done
[ "$(ls "$TMP/frames" | wc -l)" -eq 3 ] || fail "snapshot wrote $(ls "$TMP/frames")"

# --- bad input: exit 2, a message, no output file ---------------------------------------------
expect_2() {  # expect_2 NAME OUTPUT COMMAND...
  local name=$1 out=$2
  shift 2
  "$@" </dev/null >"$TMP/$name.log" 2>&1
  local code=$?
  [ $code -eq 2 ] || fail "$name: exit code $code, not 2: $(cat "$TMP/$name.log")"
  grep -q "^swarmsense: " "$TMP/$name.log" || fail "$name: no message: $(cat "$TMP/$name.log")"
  [ -e "$out" ] && fail "$name: $out exists"
  ls "$(dirname "$out")" 2>/dev/null | grep -q part && fail "$name: a temporary file was left"
  return 0
}
expect_2 codec "$TMP/codec.mp4" "$BIN" render "$RUN" --codec nope -o "$TMP/codec.mp4"
grep -q "unknown video codec 'nope'" "$TMP/codec.log" || fail "codec: $(cat "$TMP/codec.log")"
expect_2 path "$TMP/no/such/dir/a.mp4" "$BIN" render "$RUN" -o "$TMP/no/such/dir/a.mp4"
grep -q -- "-o $TMP/no/such/dir/a.mp4: cannot write it: folder $TMP/no/such/dir does not exist" \
  "$TMP/path.log" || fail "path: $(cat "$TMP/path.log")"
expect_2 size "$TMP/size.mp4" "$BIN" render "$RUN" --size 161x120 -o "$TMP/size.mp4"
expect_2 wrap "$TMP/wrap.mp4" "$BIN" render "$RUN" --size 4294967312x16 -o "$TMP/wrap.mp4"
expect_2 avi "$TMP/x.avi" "$BIN" render "$RUN" -o "$TMP/x.avi"
grep -q "videos are written as MP4 only" "$TMP/avi.log" || fail "avi: $(cat "$TMP/avi.log")"
expect_2 flag "$TMP/flag.mp4" "$BIN" render "$RUN" --shadows on -o "$TMP/flag.mp4"
expect_2 switch "$TMP/switch.mp4" "$BIN" render "$RUN" --trails maybe -o "$TMP/switch.mp4"
expect_2 no_output "$TMP/none.mp4" "$BIN" render "$RUN"
expect_2 at "$TMP/at" "$BIN" snapshot "$RUN" --at 5,61 -o "$TMP/at"
printf 'render:\n  shadows: true\n' >"$TMP/style.yaml"
expect_2 style "$TMP/style.mp4" "$BIN" render "$RUN" --style "$TMP/style.yaml" -o "$TMP/style.mp4"
grep -q "style.yaml" "$TMP/style.log" || fail "style: $(cat "$TMP/style.log")"
echo "render_cli_test: ok"
