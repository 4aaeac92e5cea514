#!/usr/bin/env python3
"""Recomputes sensor readings and message ranges of a `replay --record` file from its recorded
positions, with h5py and numpy only (no code shared with the simulator), following SPEC.md and
docs/recording.md:

  foraging FILE.h5       prey sensor k of experiment A at every step s >= 1: from the robot's
                         pose and the preys at row s - 1 (sensing happens before the step's
                         motion and consumption) and the range and opening of row s, the
                         reading is (range - d) / range of the closest prey with d < range and
                         |bearing - axis_k| < opening / 2, else 0 (SPEC: cone sensors).
  messages FILE.h5       every message of experiment B delivered at step s: the sender posted
                         at step s - 1 from its pose at row s - 2, the receiver is at row s - 1;
                         their distance is the recorded one and below the communication range;
                         and every receiver within range of a sender that posted got it.
Exits 1 with a message on the first mismatch; prints what it checked."""
import sys

import h5py
import numpy as np

TOLERANCE = 1e-6


def wrap(angle):
    """Angle in (-pi, pi]."""
    return np.arctan2(np.sin(angle), np.cos(angle))


def fail(text):
    print("FAIL: " + text)
    sys.exit(1)


def check_foraging(path):
    f = h5py.File(path, "r")
    names = list(f.attrs["input_names"])
    axes = f.attrs["sector_directions"]
    x, y, heading = f["robots/x"][:, 0], f["robots/y"][:, 0], f["robots/heading"][:, 0]
    px, py = f["preys/x"][:], f["preys/y"][:]
    ranges, openings = f["robots/sensor_range"][:, 0], f["robots/sensor_opening"][:, 0]
    inputs = f["robots/inputs"][:, 0, :]
    checked = nonzero = 0
    for s in range(1, len(x)):
        dx, dy = px[s - 1] - x[s - 1], py[s - 1] - y[s - 1]
        d = np.hypot(dx, dy)
        bearing = np.arctan2(dy, dx) - heading[s - 1]
        for k, axis in enumerate(axes):
            inside = (d < ranges[s]) & (np.abs(wrap(bearing - axis)) < 0.5 * openings[s])
            want = (ranges[s] - d[inside].min()) / ranges[s] if inside.any() else 0.0
            got = inputs[s, names.index("prey_%d" % k)]
            if abs(want - got) > TOLERANCE:
                fail("step %d prey_%d: recorded %r, recomputed %r" % (s, k, got, want))
            checked += 1
            nonzero += want > 0
    if nonzero == 0:
        fail("no prey sensor saw a prey: nothing was really checked")
    print("foraging: %d prey-sensor readings recomputed (%d non-zero), all within %g"
          % (checked, nonzero, TOLERANCE))


def check_messages(path):
    f = h5py.File(path, "r")
    comm_range = f.attrs["comm_range"]
    x, y = f["robots/x"][:], f["robots/y"][:]
    posted = f["robots/posted"][:]
    step, sender = f["messages/step"][:], f["messages/sender"][:]
    receiver, distance = f["messages/receiver"][:], f["messages/distance"][:]
    if len(step) == 0:
        fail("no message was delivered: nothing to check")
    delivered = set()
    for s, a, b, dist in zip(step, sender, receiver, distance):
        if s < 2:
            fail("a message delivered at step %d (the first can arrive at step 2)" % s)
        want = np.hypot(x[s - 2, a] - x[s - 1, b], y[s - 2, a] - y[s - 1, b])
        if abs(want - dist) > TOLERANCE:
            fail("step %d message %d -> %d: recorded distance %r, recomputed %r" % (s, a, b, dist, want))
        if not want < comm_range:
            fail("step %d message %d -> %d: %r m apart, out of the %r m range" % (s, a, b, want, comm_range))
        if posted[s - 1, a] != 1:
            fail("step %d: robot %d did not post at step %d but its message arrived" % (s, a, s - 1))
        delivered.add((int(s), int(a), int(b)))
    # every robot in range of a sender that posted received its message
    expected = 0
    for s in range(2, len(x)):
        for a in np.flatnonzero(posted[s - 1]):
            d = np.hypot(x[s - 2, a] - x[s - 1], y[s - 2, a] - y[s - 1])
            for b in np.flatnonzero(d < comm_range - TOLERANCE):
                if b != a:
                    expected += 1
                    if (s, int(a), int(b)) not in delivered:
                        fail("step %d: robot %d was %r m from sender %d but got nothing" % (s, b, d[b], a))
    print("messages: %d messages' ranges recomputed within %g, %d expected deliveries all present"
          % (len(step), TOLERANCE, expected))


if __name__ == "__main__":
    checks = {"foraging": check_foraging, "messages": check_messages}
    if len(sys.argv) != 3 or sys.argv[1] not in checks:
        sys.exit("usage: check_record.py foraging|messages FILE.h5")
    checks[sys.argv[1]](sys.argv[2])
