#!/usr/bin/env bash
# Every C++ file the project tracks is formatted as its own .clang-format says (issue 31):
# clang-format --dry-run --Werror fails on each file it would change. A badly formatted file
# written here (a whole function on one line) is the control that shows the check can fail.
#
#   bash clang_format_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u
. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
command -v clang-format >/dev/null || fail "clang-format: not installed (scripts/setup.sh installs it)"

# the tracked C++ files (git ls-files; a source tree without .git lists them with find)
if git -C "$SRC" rev-parse --git-dir >/dev/null 2>&1; then
  mapfile -t FILES < <(git -C "$SRC" ls-files '*.cc' '*.h')
else
  mapfile -t FILES < <(cd "$SRC" && find src scenarios renderers tests python -name '*.cc' -o -name '*.h')
fi
((${#FILES[@]} > 100)) || fail "only ${#FILES[@]} C++ files found under $SRC"

# the control: a function on one line, with a run of spaces, must be reported
cp "$SRC/.clang-format" "$TMP/.clang-format"
printf 'int f() { int a = 1;   return a; }\n' > "$TMP/control.cc"
clang-format --dry-run --Werror "$TMP/control.cc" 2>/dev/null \
  && fail "clang-format accepted a badly formatted control file"

# every tracked file: none may differ from its formatted self
BAD=()
for f in "${FILES[@]}"; do
  clang-format --dry-run --Werror "$SRC/$f" >/dev/null 2>&1 || BAD+=("$f")
done
((${#BAD[@]} == 0)) || fail "${#BAD[@]} files differ from .clang-format (fix with: clang-format -i ${BAD[*]:0:5} ...)"
echo "ok: ${#FILES[@]} C++ files formatted as .clang-format says"
