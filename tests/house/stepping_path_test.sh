#!/usr/bin/env bash
# The stepping path includes no YAML (issue 31.5): no header a scenario's episode includes,
# directly or through others, reaches yaml-cpp. Configs are read before a trial, so a trial's
# code has no need of the parser. The include closure is the compiler's own (c++ -M, with the
# build's include folders from compile_commands.json); config_node.h, which does include
# yaml-cpp, is the control that shows the check can fail.
#
#   bash stepping_path_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u
. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
COMMANDS=$(dirname "$BIN")/compile_commands.json
[ -f "$COMMANDS" ] || fail "$COMMANDS: missing (CMAKE_EXPORT_COMPILE_COMMANDS is on in CMakeLists.txt)"

# the -I and -isystem folders of the first compile command (every target shares them)
mapfile -t FLAGS < <(/usr/bin/python3 - "$COMMANDS" <<'PY'
import json, shlex, sys
entry = json.load(open(sys.argv[1]))[0]
words = entry.get("arguments") or shlex.split(entry["command"])
for i, w in enumerate(words):
    if w in ("-I", "-isystem"):
        print(w); print(words[i + 1])
    elif w.startswith("-I") or w.startswith("-isystem"):
        print(w)
PY
)
# yaml_headers HEADER: the yaml-cpp headers in HEADER's include closure, one per line
yaml_headers() { c++ -std=c++20 "${FLAGS[@]}" -x c++ -M "$1" 2>"$TMP/err" | tr ' ' '\n' | grep yaml-cpp; }

[ -n "$(yaml_headers "$SRC/src/config/config_node.h")" ] ||
  fail "the control src/config/config_node.h shows no yaml-cpp: the check is broken ($(cat "$TMP/err"))"
count=0
for header in "$SRC"/scenarios/*/*_episode.h "$SRC"/src/eval/*.h; do
  found=$(yaml_headers "$header" | head -1)
  [ -z "$found" ] || fail "${header#"$SRC"/} reaches yaml-cpp ($found)"
  count=$((count + 1))
done
echo "stepping_path_test: ok ($count headers, none reaches yaml-cpp)"
