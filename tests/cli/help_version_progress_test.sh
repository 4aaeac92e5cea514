#!/usr/bin/env bash
# The command line as a newcomer meets it: help in its three spellings, --version with the git
# revision, and what `evolve` prints (the run's size first, generations numbered from 0 as in
# generations.csv, the estimate).
#
#   bash help_version_progress_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"

# --- help: `VERB --help`, `VERB -h` and `help VERB` print that verb's usage, exit 0 ---------
for form in "evolve --help" "evolve -h" "help evolve"; do
  # shellcheck disable=SC2086
  out=$("$BIN" $form 2>&1) || fail "'$form' exited with $?: $out"
  [ "$(echo "$out" | head -1)" = "  swarmsense evolve CONFIG [--generations N] [--population N] [--samples N] [--steps N]" ] ||
    fail "'$form' does not start with evolve's synopsis: $out"
  echo "$out" | grep -q "swarmsense render" && fail "'$form' prints other verbs too"
done
"$BIN" render -h | grep -q "LOOK FLAGS: --quality" || fail "render -h lacks the look flags"
"$BIN" evaluate RUN_DIR_THAT_DOES_NOT_EXIST --help >/dev/null ||
  fail "--help must win over a missing run folder"
# every verb in `help` has its own help
for verb in evolve evaluate replay view transfer robustness scene bench render snapshot bench-render campaign scenarios report; do
  "$BIN" help "$verb" | grep -q "swarmsense $verb" || fail "help $verb"
  "$BIN" help | grep -q "swarmsense $verb" || fail "help lists no $verb"
done

# --- --version: version, the checkout's git revision, MuJoCo's version ----------------------
version=$("$BIN" --version) || fail "--version exited with $?"
echo "$version" | grep -Eq '^swarmsense [0-9]+\.[0-9]+\.[0-9]+ \(git ([0-9a-f]{12}(-dirty)?|unknown), MuJoCo 2\.2\.2\)$' ||
  fail "--version: $version"
if head=$(git -C "$SRC" rev-parse --short=12 HEAD 2>/dev/null); then
  echo "$version" | grep -q "git $head" || fail "--version names not the checkout's HEAD $head: $version"
fi

# --- evolve's console: size first, generations 0..G-1 as in generations.csv -----------------
"$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --population 6 --generations 2 --samples 3 \
  --steps 50 --threads 1 --out "$TMP/run" >"$TMP/evolve.log" 2>&1 ||
  fail "evolve exited with $?: $(cat "$TMP/evolve.log")"
# 6 genomes x 3 samples = 18 trials per generation, 18 x 2 x 50 = 1800 control steps in all
grep -q "^run size: generations 0-1, 6 genomes x 3 samples = 18 trials of 50 control steps each per generation (1800 control steps in all)$" \
  "$TMP/evolve.log" || fail "no size line: $(cat "$TMP/evolve.log")"
[ "$(grep -c '^gen ' "$TMP/evolve.log")" = 2 ] || fail "not 2 generation lines: $(cat "$TMP/evolve.log")"
grep -q "^gen 0 of 0-1  best " "$TMP/evolve.log" || fail "first generation is not 0"
grep -q "^gen 1 of 0-1  best " "$TMP/evolve.log" || fail "second generation is not 1"
# the same numbers as the file: generation 1's best in generations.csv
best1=$(awk -F, '$1 == 1 {printf "%.4f", $2}' "$TMP/run/generations.csv")
grep -q "^gen 1 of 0-1  best $best1 " "$TMP/evolve.log" ||
  fail "console best of generation 1 is not generations.csv's $best1"
grep -q "run size:" "$TMP/run/log.txt" || fail "log.txt lacks the size line"
echo "ok"
