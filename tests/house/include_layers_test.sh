#!/usr/bin/env bash
# Includes run one way (issue 31.5): the project's folders stand in one order, lowest first,
# and a file may include the project's headers only from its own folder or from a folder
# below its own. So no two folders include each other, directly or around a cycle, and
# nothing in src/ (but the command line) or scenarios/ reaches the renderers. A header of a
# higher folder included from a lower one, made here in a copy, is the control that shows the
# check can fail.
#
#   bash include_layers_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u
. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
SRC=${2:?usage: include_layers_test.sh SWARMSENSE_BINARY SOURCE_DIR}
make_temp_dir

# layers ROOT: each file's folder, and every include of a project header against the order
layers() {
  /usr/bin/python3 - "$1" <<'PY'
import os, re, sys
ORDER = ["src/core", "src/config", "src/stats", "src/control", "src/evolution", "src/physics",
         "src/sensors", "src/comm", "src/memory", "src/faults", "src/eval", "src/record",
         "src/run", "src/mpi", "scenarios", "renderers", "src/cli", "python"]
rank = {folder: k for k, folder in enumerate(ORDER)}
root = sys.argv[1]

def folder_of(path):
    parts = path.split("/")
    return "/".join(parts[:2]) if parts[0] == "src" else parts[0]

include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
bad, files = [], 0
for top in ("src", "scenarios", "renderers", "python"):
    for dirpath, _, names in os.walk(os.path.join(root, top)):
        for name in sorted(names):
            if not name.endswith((".cc", ".h")):
                continue
            path = os.path.relpath(os.path.join(dirpath, name), root)
            home = folder_of(path)
            if home not in rank:
                bad.append("%s: folder %s is not in the order (add it to this test and docs/layout.md)" % (path, home))
                continue
            files += 1
            for line_no, line in enumerate(open(os.path.join(root, path), encoding="utf-8"), 1):
                m = include.match(line)
                if not m or "/" not in m.group(1):
                    continue
                target = folder_of(m.group(1))
                if target in rank and rank[target] > rank[home]:
                    bad.append("%s:%d: includes %s, but %s stands below %s" % (path, line_no, m.group(1), home, target))
print("files %d" % files)
for b in bad:
    print(b)
PY
}

# the control: a copy of one core header that includes a run header must be reported
mkdir -p "$TMP/tree/src/core" "$TMP/tree/src/run"
printf '#pragma once\n#include "src/run/campaign.h"\n' > "$TMP/tree/src/core/upward.h"
printf '#pragma once\n' > "$TMP/tree/src/run/campaign.h"
layers "$TMP/tree" > "$TMP/control.txt"
grep -q "src/core/upward.h:2: includes src/run/campaign.h" "$TMP/control.txt" \
  || fail "an upward include in the control tree was not reported: $(cat "$TMP/control.txt")"

# the project itself
layers "$SRC" > "$TMP/tree.txt"
files=$(sed -n 's/^files //p' "$TMP/tree.txt")
((files > 150)) || fail "only $files source files found under $SRC"
if grep -qv '^files ' "$TMP/tree.txt"; then
  fail "includes against the folders' order:
$(grep -v '^files ' "$TMP/tree.txt")"
fi
echo "ok: $files files include only their own folder or folders below it"
