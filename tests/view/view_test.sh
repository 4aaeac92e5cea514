#!/usr/bin/env bash
# `swarmsense view` on a tiny experiment-B run (20 predators, 600 steps, a genome that drives
# straight ahead so that messages and estimates happen), driven in headless Chromium by
# drive_viewer.js over the DevTools protocol: the page loads from file:// with nothing fetched
# from outside, scrubbing with the slider changes the canvas, clicking the "trails" checkbox
# changes it and clicking it again restores it, following a predator changes it, playing at 50x
# reaches the end, and a clicked predator's panel shows the values
# `replay --record` wrote for that predator at that step (inputs, outputs, hidden states, to
# float32 precision). A screenshot is kept in the test folder: view_page_screenshot.png.
#
#   bash view_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
PY=/usr/bin/python3
STEP=300
ROBOT=3
SCREENSHOT=$PWD/view_page_screenshot.png

[ -x /usr/bin/chromium ] || fail "/usr/bin/chromium is missing (Debian package chromium, scripts/setup.sh)"
command -v node >/dev/null || fail "node is missing (Debian package nodejs, scripts/setup.sh)"
$PY -c 'import h5py' 2>/dev/null || fail "python3-h5py is missing (scripts/setup.sh)"

# a tiny run, and a genome that drives straight ahead (output biases 3, every other gene 0)
"$BIN" evolve "$SRC/configs/predator_prey/collective.yaml" --population 6 --generations 1 --samples 1 \
  --steps 600 --threads 2 --out "$TMP/b" >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?: $(cat "$TMP/evolve.log")"
sed -E 's/^([0-9]+) [^ ]+  # (bias out:.*)$/\1 3  # \2/; t; s/^([0-9]+) [^ ]+  # /\1 0  # /' \
  "$TMP/b/best.txt" >"$TMP/straight.txt"
TRIAL=(--genome "$TMP/straight.txt" --sample 8)

# the page, and the same trial recorded
"$BIN" view "$TMP/b" "${TRIAL[@]}" -o "$TMP/trial.html" >"$TMP/view.log" 2>&1 || fail "view exited with $?: $(cat "$TMP/view.log")"
grep -q "^wrote $TMP/trial.html (601 steps, 20 predators)$" "$TMP/view.log" || fail "view said: $(cat "$TMP/view.log")"
"$BIN" replay "$TMP/b" "${TRIAL[@]}" --record "$TMP/trial.h5" >"$TMP/replay.log" 2>&1 || fail "replay exited with $?"
[ "$(head -n 1 "$TMP/view.log")" = "$(head -n 1 "$TMP/replay.log")" ] || fail "view and replay ran different trials"
# self-contained: no address to fetch anything from
grep -Eq '(src|href)="(https?:)?//|https?://' "$TMP/trial.html" && fail "the page refers to something outside itself"

# drive it
node "$SRC/tests/view/drive_viewer.js" "$TMP/trial.html" "$STEP" "$ROBOT" "$SCREENSHOT" >"$TMP/driven.json" 2>"$TMP/node.err" ||
  fail "drive_viewer.js: $(cat "$TMP/driven.json" "$TMP/node.err")"
$PY - "$TMP/driven.json" "$TMP/trial.h5" "$STEP" "$ROBOT" <<'PYEOF' || fail "the page did not behave: $(cat "$TMP/driven.json")"
import json, sys
import h5py, numpy as np
out = json.load(open(sys.argv[1]))
f = h5py.File(sys.argv[2], "r")
step, robot = int(sys.argv[3]), int(sys.argv[4])
assert out["status"] == "ready", out["status"]
assert out["steps"] == 601, out["steps"]
# experiment B has messages and estimates, no memories, nest or clusters: no toggle or legend
# entry for those; the toolbar is one row at 1400 px (a row of controls is about 30 px high)
assert out["toggles"] == ["sectors", "links", "estimates", "trails"], out["toggles"]
assert out["legend"] == ["predator", "selected / followed", "sensor sectors", "messages", "estimates (x)",
                         "prey robot", "eaten / captured now"], out["legend"]
assert out["headerHeight"] < 2 * out["titleHeight"] + 12, (out["headerHeight"], out["titleHeight"])
# scrubbing to STEP changes the canvas; the trails toggle changes it, and back
assert out["stepAfterScrub"] == step, out["stepAfterScrub"]
assert out["hashScrubbed"] != out["hashStep0"], "scrubbing did not change the canvas"
assert out["trailsChecked"] is False, "clicking the trails checkbox did not uncheck it"
assert out["hashTrailsOff"] != out["hashScrubbed"], "trails off did not change the canvas"
assert out["hashTrailsOn"] == out["hashScrubbed"], "trails on again did not restore the canvas"
# the clicked predator's panel: its recorded inputs, outputs, hidden states at STEP
assert out["selected"] == robot, out["selected"]
assert out["panelTitle"] == "predator %d at step %d" % (robot, step), out["panelTitle"]
want = np.concatenate([f["robots/inputs"][step, robot], f["robots/outputs"][step, robot], f["robots/hidden"][step, robot]])
got = np.array(out["panel"])
assert got.shape == want.shape, (got.shape, want.shape)
assert np.allclose(got, want, rtol=1e-6, atol=1e-7), list(zip(got, want))
assert (want != 0).sum() >= 3, "too few non-zero values to tell robots apart"
# another predator's values differ (the panel is not showing the wrong robot)
other = np.concatenate([f["robots/inputs"][step, robot + 1], f["robots/outputs"][step, robot + 1], f["robots/hidden"][step, robot + 1]])
assert not np.allclose(got, other, rtol=1e-6, atol=1e-7) or np.allclose(want, other)
# following the predator changes the view
assert out["hashFollow"] != out["hashBeforeFollow"], "following a robot did not change the canvas"
# playing 2 s at 50x (500 steps/s of wall time) reaches the end of the 600 steps
assert out["stepAfterPlay"] == 600 and out["playFrames"] > 0, (out["stepAfterPlay"], out["playFrames"])
print("view: loaded in %.0f ms; %d values of predator %d at step %d as recorded; %d frames in 2 s of play, %.1f ms to draw one"
      % (out["loadMs"], len(got), robot, step, out["playFrames"], out["playDrawMsMean"]))
PYEOF
[ -s "$SCREENSHOT" ] || fail "no screenshot"
echo "view_test: ok"
