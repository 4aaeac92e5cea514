"""The one palette of swarmsense, a copy of src/core/palette.h (tests/core/palette_test.py
compares them): the colours of robots, preys, sensor fields, messages, estimates, trails ... in
the video, the viewer and this report. RGB in 0..1; hex() gives matplotlib's "#rrggbb"."""

import math
import struct

PALETTE = {
    "floor":          (0.93, 0.93, 0.93),  # arena floor (models/arena.xml)
    "water":          (0.16, 0.42, 0.62),  # aquatic ground (models/arena.xml)
    "wall":           (0.35, 0.35, 0.40),  # arena walls and obstacles
    "background":     (1.0, 1.0, 1.0),  # beyond the floor
    "robot":          (0.95, 0.55, 0.10),  # every robot: A, B's predators, C, drones
    "carrying":       (0.05, 0.05, 0.05),  # a robot carrying a resource unit (C)
    "prey":           (0.10, 0.65, 0.10),  # preys: A's markers, B's prey robots
    "resource":       (0.10, 0.65, 0.10),  # C's resource cluster: collected, as preys
    "nest":           (0.48, 0.31, 0.84),  # C's nest disc
    "intruder":       (0.75, 0.10, 0.10),  # the intruder boat
    "target_sector":  (0.10, 0.35, 0.95),  # prey / resource / intruder sensors
    "wall_sector":    (0.35, 0.35, 0.40),  # wall sensors: the walls' grey
    "robot_sector":   (0.60, 0.25, 0.80),  # robot sensors
    "trail":          (0.45, 0.45, 0.50),  # a robot's path
    "link":           (0.00, 0.60, 0.55),  # a message: teal, no body's colour
    "estimate":       (0.90, 0.00, 0.75),  # an estimated target position
    "memory":         (0.55, 0.35, 0.00),  # a remembered place (C)
    "ink":            (0.08, 0.08, 0.08),  # rings, heading marks, rims, scale bar
    "highlight":      (0.88, 0.06, 0.18),  # viewer: the selected robot, an eaten prey
    "water_trail":    (0.92, 0.95, 1.00),  # white wakes
    "water_link":     (0.30, 0.95, 0.40),  # green
    "thrust_forward": (1.00, 0.90, 0.00),  # yellow
    "thrust_reverse": (0.80, 0.30, 1.00),  # purple
}


def hex(name):
    """The palette colour `name` as "#rrggbb", each component rounded as viewer_page.cc rounds
    the header's float (0.9f is 0.89999998: 229, where the double 0.9 would give 230)."""
    as_float = [struct.unpack("f", struct.pack("f", v))[0] for v in PALETTE[name]]
    return "#" + "".join("%02x" % int(math.floor(255 * v + 0.5)) for v in as_float)
