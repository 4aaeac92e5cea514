#!/usr/bin/env bash
# A finished run of 2 generations extended with `evolve --resume RUN --generations 4` ends
# with the files of a run started with 4 generations: generations.csv (the `seconds` column
# aside), every genome, best.txt, the checkpoint (seconds aside) and config.yaml but for the
# comment line that records the extension (which log.txt records too). Also: a finished run
# resumed without --generations says how to extend it; fewer generations are refused (exit 2,
# nothing changed); `-o DIR` and `--flag=value` start a run as `--out DIR` and `--flag value`.
#
#   bash extend_run_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
FLAGS=(--population 8 --samples 2 --steps 100 --threads 2)

strip_seconds() { awk '/^history /{h=$2; print; next} h>0 {$7="S"; h--} {print}' "$1" | grep -v '^checksum '; }
snapshot() { (cd "$1" && find . -type f ! -name log.txt | sort | xargs md5sum); }

# 1. two generations (as --flag=value and -o), then the reference of four (as --flag value, --out)
"$BIN" evolve "$CONFIG" "${FLAGS[@]}" --generations=2 -o "$TMP/extended" >"$TMP/start.log" 2>&1 ||
  fail "evolve --generations=2 -o exited with $?: $(cat "$TMP/start.log")"
"$BIN" evolve "$CONFIG" "${FLAGS[@]}" --generations 4 --out "$TMP/reference" >"$TMP/ref.log" 2>&1 ||
  fail "reference run exited with $?: $(cat "$TMP/ref.log")"

# 2. resumed without --generations: nothing done, and the way to extend it said
snapshot "$TMP/extended" >"$TMP/before.md5"
"$BIN" evolve --resume "$TMP/extended" >"$TMP/noop.log" 2>&1 || fail "resuming a finished run exited with $?"
grep -qF "run finished: all 2 generations are done; \`swarmsense evolve --resume $TMP/extended --generations N\` with N > 2 extends it" \
  "$TMP/noop.log" || fail "no hint to extend: $(cat "$TMP/noop.log")"

# 3. fewer generations than the run has: refused, nothing changed
"$BIN" evolve --resume "$TMP/extended" --generations 1 >"$TMP/fewer.log" 2>&1
code=$?
[ $code -eq 2 ] || fail "--generations 1 on a 2-generation run exited with $code"
grep -qxF "swarmsense: --generations 1: $TMP/extended is a run of 2 generations; --resume extends a run (give more), it never shortens one" \
  "$TMP/fewer.log" || fail "--generations 1: $(cat "$TMP/fewer.log")"
snapshot "$TMP/extended" >"$TMP/after.md5"
diff "$TMP/before.md5" "$TMP/after.md5" >/dev/null || fail "a refused or empty resume changed files"

# 4. extended to four generations
"$BIN" evolve --resume "$TMP/extended" --generations 4 >"$TMP/extend.log" 2>&1 ||
  fail "extending exited with $?: $(cat "$TMP/extend.log")"
grep -q "^run $TMP/extended: 4 generations" "$TMP/extend.log" || fail "extension: $(cat "$TMP/extend.log")"
NOTE="# extended from 2 to 4 generations (evolve --resume --generations 4) on $(date +%Y-%m-%d)"
[ "$(tail -n 1 "$TMP/extended/config.yaml")" = "$NOTE" ] ||
  fail "config.yaml's last line: $(tail -n 1 "$TMP/extended/config.yaml")"
grep -qF "${NOTE#\# }" "$TMP/extended/log.txt" || fail "log.txt does not record the extension"

# 5. the files of the 4-generation run
diff <(grep -v '^#' "$TMP/extended/config.yaml") "$TMP/reference/config.yaml" >/dev/null ||
  fail "config.yaml differs from the 4-generation run's (the comment aside)"
diff <(cut -d, -f1-7 "$TMP/extended/generations.csv") <(cut -d, -f1-7 "$TMP/reference/generations.csv") \
  >/dev/null || fail "generations.csv differs from the 4-generation run's"
diff -r "$TMP/extended/genomes" "$TMP/reference/genomes" >/dev/null || fail "genomes/ differ"
cmp -s "$TMP/extended/best.txt" "$TMP/reference/best.txt" || fail "best.txt differs"
diff <(strip_seconds "$TMP/extended/checkpoint.txt") <(strip_seconds "$TMP/reference/checkpoint.txt") \
  >/dev/null || fail "checkpoint.txt differs from the 4-generation run's (seconds aside)"

# 6. stopped between the extension's two writes: config.yaml extended, checkpoint.txt not yet
#    (the 2-generation run's): resuming accepts it and ends as the 4-generation run
"$BIN" evolve "$CONFIG" "${FLAGS[@]}" --generations 2 --out "$TMP/torn" >/dev/null 2>&1 || fail "torn: start"
cp "$TMP/torn/checkpoint.txt" "$TMP/torn.checkpoint"
"$BIN" evolve --resume "$TMP/torn" --generations 4 --threads 1 >/dev/null 2>&1 || fail "torn: extend"
rm -rf "$TMP/torn/genomes/gen_000002.txt" "$TMP/torn/genomes/gen_000003.txt"
cp "$TMP/torn.checkpoint" "$TMP/torn/checkpoint.txt"
"$BIN" evolve --resume "$TMP/torn" >"$TMP/torn.log" 2>&1 || fail "torn: resume exited with $?: $(cat "$TMP/torn.log")"
diff <(strip_seconds "$TMP/torn/checkpoint.txt") <(strip_seconds "$TMP/reference/checkpoint.txt") \
  >/dev/null || fail "torn: checkpoint.txt differs from the 4-generation run's"
diff -r "$TMP/torn/genomes" "$TMP/reference/genomes" >/dev/null || fail "torn: genomes/ differ"

echo "PASS extend_run_test"
