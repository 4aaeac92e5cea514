"""One palette (src/core/palette.h) for the video, the viewer and the report: the header's
values parsed from its text equal report/palette.py's, the models' body colours (rgba) are the
palette's, and a viewer page (given as argv[1]) carries the palette as "#rrggbb" JSON.

    python3 palette_test.py SOURCE_DIR [VIEWER_PAGE.html]
"""

import json
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

SRC = sys.argv[1]
sys.path.insert(0, os.path.join(SRC, "report"))
import palette  # noqa: E402

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def snake(name):
    """kTargetSector -> target_sector."""
    return re.sub(r"(?<!^)([A-Z])", r"_\1", name).lower()


# the header: every `inline constexpr Rgb kName = {r, g, b};` (clang-format may break it after
# a comma), and the kPalette table's names
header = open(os.path.join(SRC, "src/core/palette.h")).read()
constants = {snake(n): tuple(float(v) for v in rgb) for n, *rgb in re.findall(
    r"inline constexpr Rgb k(\w+) = \{([\d.]+)f,\s*([\d.]+)f,\s*([\d.]+)f\};", header)}
table = re.findall(r'\{"(\w+)", k(\w+)\}', header)
check(len(constants) >= 20, "the header has %d colours; its format changed?" % len(constants))
check(sorted(n for n, _ in table) == sorted(constants),
      "kPalette names %s != the constants %s" % (sorted(n for n, _ in table), sorted(constants)))
check(all(snake(k) == n for n, k in table), "a kPalette name is not its constant's snake case")
# the report's copy
check(palette.PALETTE == constants,
      "report/palette.py differs from src/core/palette.h: %s" %
      {k: (palette.PALETTE.get(k), constants.get(k)) for k in set(palette.PALETTE) | set(constants)
       if palette.PALETTE.get(k) != constants.get(k)})
# hand-checked: the robots' orange and its hex (0.95 x 255 = 242.25, 0.55: 140.25, 0.1f: 25.5+)
check(constants.get("robot") == (0.95, 0.55, 0.10), "robot is %s" % (constants.get("robot"),))
check(palette.hex("robot") == "#f28c1a", "hex(robot) is %s" % palette.hex("robot"))
check(palette.hex("estimate") == "#e500bf", "hex(estimate) is %s (0.9f x 255 = 229.49...)"
      % palette.hex("estimate"))

# the models' colours: each file's named geoms (rgb of rgba) are the palette entry's
MODELS = {
    "robot": ["foraging_robot_kinematic", "foraging_robot_wheeled", "foraging_robot_aquatic",
              "epuck_kinematic", "epuck_wheeled", "epuck_aquatic", "forager_kinematic",
              "forager_wheeled", "forager_aquatic", "drone_kinematic", "drone_aquatic"],
    "prey": ["prey", "prey_robot_kinematic", "prey_robot_wheeled", "prey_robot_aquatic"],
    "intruder": ["intruder_kinematic", "intruder_aquatic"],
    "nest": ["nest"],
    "resource": ["resource_cluster"],
}
BODY_GEOMS = {"chassis", "hull", "bumper", "marker", "disc"}
for name, files in MODELS.items():
    for stem in files:
        root = ElementTree.parse(os.path.join(SRC, "models", stem + ".xml")).getroot()
        geoms = [g for g in root.iter("geom") if g.get("name") in BODY_GEOMS and g.get("rgba")]
        check(geoms, "models/%s.xml has no body geom (%s)" % (stem, sorted(BODY_GEOMS)))
        for g in geoms:
            rgb = tuple(float(v) for v in g.get("rgba").split()[:3])
            check(all(abs(a - b) < 1e-9 for a, b in zip(rgb, constants[name])),
                  "models/%s.xml geom %s is %s, the palette's %s is %s"
                  % (stem, g.get("name"), rgb, name, constants[name]))
arena = ElementTree.parse(os.path.join(SRC, "models/arena.xml")).getroot()
classes = {d.get("class"): d.find("geom") for d in arena.iter("default") if d.get("class")}
for name in ("floor", "water", "wall"):
    rgba = classes[name].get("rgba") if name in classes and classes[name] is not None else None
    check(rgba and tuple(float(v) for v in rgba.split()[:3]) == constants[name],
          "models/arena.xml class %s is %s, the palette's %s" % (name, rgba, constants[name]))

# the viewer page's JSON: the same colours, as viewer_page.cc rounds them
if len(sys.argv) > 2:
    page = open(sys.argv[2]).read()
    meta = json.loads(re.search(r'<script type="application/json" id="meta">(.*?)</script>',
                                page, re.S).group(1))
    injected = meta.get("palette", {})
    check(sorted(injected) == sorted(constants), "the page's palette names: %s" % sorted(injected))
    for name in constants:
        check(injected.get(name) == palette.hex(name),
              "the page's %s is %s, the header's %s" % (name, injected.get(name), palette.hex(name)))
    check(injected.get("robot") == "#f28c1a", "the page's robot is %s" % injected.get("robot"))

if failures:
    print("FAIL (palette_test):\n  " + "\n  ".join(failures))
    sys.exit(1)
print("palette: %d colours, header = report/palette.py = models%s" %
      (len(constants), " = viewer page" if len(sys.argv) > 2 else ""))
