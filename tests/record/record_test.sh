#!/usr/bin/env bash
# replay --record on tiny runs of every scenario: recording leaves the trial unchanged (same
# printed result with and without it), the file has every documented array with one row per
# step 0 .. steps, and a reader sharing no code with the simulator (check_record.py: h5py and
# numpy) recomputes experiment A's prey-sensor readings and experiment B's message ranges from
# the recorded positions; the same reader fails on a file whose preys or messages were moved.
#
#   bash record_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
PY=/usr/bin/python3
CHECK=$SRC/tests/record/check_record.py

$PY -c 'import h5py' 2>/dev/null || fail "python3-h5py is missing (scripts/setup.sh)"

# $1 config, $2 run folder, $3 steps: a tiny evolution
evolve() {
  "$BIN" evolve "$SRC/$1" --population 6 --generations 1 --samples 1 --steps "$3" --threads 2 \
    --out "$2" >"$TMP/evolve.log" 2>&1 || fail "evolve $1 exited with $?: $(cat "$TMP/evolve.log")"
}
# $1 run, $2 file, then replay flags: replays with and without --record print the same result
record() {
  local run=$1 file=$2
  shift 2
  "$BIN" replay "$run" "$@" >"$TMP/plain.log" 2>&1 || fail "replay $run $* exited with $?: $(cat "$TMP/plain.log")"
  "$BIN" replay "$run" "$@" --record "$file" >"$TMP/record.log" 2>&1 ||
    fail "replay $run $* --record exited with $?: $(cat "$TMP/record.log")"
  [ "$(head -n 1 "$TMP/plain.log")" = "$(head -n 1 "$TMP/record.log")" ] ||
    fail "--record changed the trial: '$(head -n 1 "$TMP/plain.log")' vs '$(head -n 1 "$TMP/record.log")'"
  grep -qx "wrote $file" "$TMP/record.log" || fail "replay did not say 'wrote $file'"
  # the file's fitness and last counter row are the printed fitness
  $PY - "$file" "$(head -n 1 "$TMP/plain.log")" <<'PYEOF' || fail "$file does not hold the replayed trial"
import sys, h5py
f = h5py.File(sys.argv[1], "r")
printed = float(sys.argv[2].split("fitness ")[1].split()[0])
assert f.attrs["fitness"] == printed, (f.attrs["fitness"], printed)
assert f["counters/fitness"][-1] == printed, (f["counters/fitness"][-1], printed)
assert f["counters/fitness"][0] == 0 or f.attrs["scenario"] != "foraging"
assert int(f.attrs["seed"]) == int(sys.argv[2].split()[1])
PYEOF
}
# $1 file, $2 the arrays it must have: each with steps + 1 rows where it is per-step
has_arrays() {
  $PY - "$@" <<'PYEOF' || fail "$1 lacks arrays or rows"
import sys, h5py
f = h5py.File(sys.argv[1], "r")
rows = int(f.attrs["steps"]) + 1
for name in sys.argv[2].split():
    assert name in f, "no " + name
    table = name.split("/")[0] in ("messages", "estimates", "memories", "clusters")
    if not table:
        assert f[name].shape[0] == rows, (name, f[name].shape, rows)
for name in ("robots/x", "robots/y", "robots/heading", "robots/wheel_left", "robots/inputs", "robots/outputs",
             "robots/hidden", "time"):
    assert f[name].shape[0] == rows, (name, f[name].shape)
r = f["robots/x"].shape[1]
assert f["robots/inputs"].shape == (rows, r, len(f.attrs["input_names"])), f["robots/inputs"].shape
assert f["robots/outputs"].shape == (rows, r, len(f.attrs["output_names"]))
assert f["robots/hidden"].shape == (rows, r, int(f.attrs["hidden"]))
# step 0: nothing sensed yet; hidden states start at 0
assert (f["robots/inputs"][0] == 0).all() and (f["robots/hidden"][0] == 0).all()
assert f["time"][1] == f.attrs["dt"]
PYEOF
}

# check_and_tamper FILE.h5 CHECK PYTHON WHAT: check_record.py CHECK passes FILE.h5 (its report
# printed), and fails a copy that PYTHON (with f, the copy opened for writing) changed: WHAT.
check_and_tamper() {
  local file=$1 check=$2 tamper=$3 what=$4
  $PY "$CHECK" "$check" "$file" >"$TMP/check.log" 2>&1 || fail "$(cat "$TMP/check.log")"
  cat "$TMP/check.log"
  cp "$file" "${file%.h5}_moved.h5"
  $PY -c "import sys, h5py; f = h5py.File(sys.argv[1], 'r+'); $tamper" "${file%.h5}_moved.h5"
  $PY "$CHECK" "$check" "${file%.h5}_moved.h5" >/dev/null 2>&1 && fail "check_record.py passed a file with $what"
}

# --- experiment A: prey sensors ----------------------------------------------------------------
evolve configs/foraging/dynamic.yaml "$TMP/a" 300
record "$TMP/a" "$TMP/a.h5"
has_arrays "$TMP/a.h5" "robots/sensor_range robots/sensor_opening preys/x preys/y preys/state counters/preys"
# moved preys: the reader must notice
check_and_tamper "$TMP/a.h5" foraging 'f["preys/x"][...] = f["preys/x"][:] + 0.01' "moved preys"

# --- experiment B: messages, with a genome that drives straight ahead (output biases 3) --------
evolve configs/predator_prey/collective.yaml "$TMP/b" 600
sed -E 's/^([0-9]+) [^ ]+  # (bias out:.*)$/\1 3  # \2/; t; s/^([0-9]+) [^ ]+  # /\1 0  # /' \
  "$TMP/b/best.txt" >"$TMP/straight.txt"
[ "$(grep -c '^[0-9]* 3  # bias out' "$TMP/straight.txt")" -eq 2 ] || fail "could not write the straight genome"
record "$TMP/b" "$TMP/b.h5" --genome "$TMP/straight.txt" --sample 8
has_arrays "$TMP/b.h5" "robots/posted preys/x preys/heading preys/state messages/step messages/sender messages/receiver messages/distance estimates/robot estimates/x estimates/y counters/preys"
check_and_tamper "$TMP/b.h5" messages 'f["messages/distance"][0] += 0.01' "a wrong distance"

# --- experiment C and the intruder: memories, clusters, the nest; the intruder -----------------
evolve configs/nest_foraging/collective.yaml "$TMP/c" 100
record "$TMP/c" "$TMP/c.h5"
has_arrays "$TMP/c.h5" "robots/carrying robots/posted memories/robot memories/cluster memories/units memories/x memories/y memories/time clusters/id clusters/units clusters/x clusters/y messages/sender counters/foraged"
$PY -c 'import sys, h5py; f = h5py.File(sys.argv[1], "r"); assert f.attrs["nest_radius"] > 0; assert len(f["clusters/step"]) == f.attrs["steps"] + 1' \
  "$TMP/c.h5" || fail "c.h5: no nest radius, or not one cluster per step"
evolve configs/intruder/collective.yaml "$TMP/i" 100
record "$TMP/i" "$TMP/i.h5"
has_arrays "$TMP/i.h5" "intruder/x intruder/y intruder/heading intruder/waypoint_x intruder/waypoint_y robots/posted messages/sender estimates/x counters/covered"

# --- bad input: a folder as --record, before any work ------------------------------------------
"$BIN" replay "$TMP/a" --record "$TMP" >"$TMP/bad.log" 2>&1
[ $? -eq 2 ] || fail "--record FOLDER did not exit 2: $(cat "$TMP/bad.log")"
grep -q -- '--record' "$TMP/bad.log" || fail "--record FOLDER: message does not name --record: $(cat "$TMP/bad.log")"
echo "record_test: ok"
