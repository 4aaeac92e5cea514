#!/usr/bin/env bash
# An unexpected failure inside a run (here: out of memory, under a 700 MB address-space limit,
# for a population of 100,000 genomes) reaches the user as one line with exit code 1: what
# happened in plain words, how to resume, and where the details are (the run's log.txt, which
# records the exception). No exception text (std::bad_alloc) reaches the terminal.
#
#   bash internal_error_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
LIMIT_KB=700000

# under the limit a tiny run works (else this machine needs more to start at all: skip)
(ulimit -v $LIMIT_KB; "$BIN" evolve "$CONFIG" --generations 1 --population 6 --samples 1 \
  --steps 20 --threads 1 --out "$TMP/tiny" >/dev/null 2>&1)
if [ $? -ne 0 ]; then
  echo "SKIP internal_error_test: a tiny run does not start within $LIMIT_KB kB here"
  exit 0
fi

# 100,000 genomes do not fit: out of memory while the run writes its first checkpoint
OUT=$TMP/big
(ulimit -v $LIMIT_KB; "$BIN" evolve "$CONFIG" --generations 1 --population 100000 --samples 1 \
  --steps 1 --threads 1 --out "$OUT" >/dev/null 2>"$TMP/big.err")
RC=$?
[ "$RC" -eq 1 ] || fail "exit code $RC, not 1: $(cat "$TMP/big.err")"
[ "$(cat "$TMP/big.err")" = "swarmsense: error: out of memory; 0 of 1 generations done; resume with \`swarmsense evolve --resume $OUT\` (details in $OUT/log.txt)" ] ||
  fail "the message is: $(cat "$TMP/big.err")"
grep -q 'stopped by an error: std::bad_alloc' "$OUT/log.txt" || fail "log.txt lacks the exception: $(cat "$OUT/log.txt")"

echo "PASS internal_error_test"
