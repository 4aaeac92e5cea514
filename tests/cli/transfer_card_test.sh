#!/usr/bin/env bash
# transfer-card on a tiny experiment-A run: the CSV's header and rows (every fidelity, then the
# realities), the baseline's mean equal to evaluate's (the same seeds), the YAML's draws, the
# figure, 1 and 2 threads alike, --reality re-running one row digit for digit; and the bad
# inputs (unknown flag, K out of range, missing run folder, corrupt genome, unknown reality)
# refused with exit 2 before any file is written.
#
#   bash transfer_card_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"
on_fail() { show_tails 20 "$TMP"/*.log; }

RUN=$TMP/run
"$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --population 6 --generations 2 --samples 1 \
  --steps 100 --threads 2 --out "$RUN" >"$TMP/evolve.log" 2>&1 || fail "evolve exited with $?"

# --- the card ------------------------------------------------------------------------------------
for t in 1 2; do
  "$BIN" transfer-card "$RUN" --samples 4 --pseudo-realities 2 --seed 3 --threads $t -o "$TMP/c$t" \
    >"$TMP/card$t.log" 2>&1 || fail "transfer-card --threads $t exited with $?"
done
CSV=$TMP/c1/transfer_card.csv
[ "$(head -1 "$CSV")" = "target,kind,mean,sd,drop,a12,a12_low,a12_high,p" ] || fail "header $(head -1 "$CSV")"
# kinematic (evolved in) first, then wheeled, aquatic, then the two realities
[ "$(cut -d, -f1,2 "$CSV" | tail -n +2 | tr '\n' ' ')" = \
  "kinematic,fidelity wheeled,fidelity aquatic,fidelity reality_01,pseudo_reality reality_02,pseudo_reality " ] ||
  fail "rows: $(cut -d, -f1,2 "$CSV" | tr '\n' ' ')"
grep -q '^kinematic,fidelity,[^,]*,[^,]*,0,0.5,0.5,0.5,1$' "$CSV" || fail "baseline row $(sed -n 2p "$CSV")"
cmp -s "$CSV" "$TMP/c2/transfer_card.csv" || fail "1 and 2 threads differ"
for ext in png svg; do [ -s "$TMP/c1/transfer_card.$ext" ] || fail "no .$ext figure"; done
# the baseline is evaluate's post-evaluation: the same mean
"$BIN" evaluate "$RUN" --samples 4 --out "$TMP/evaluation.csv" >"$TMP/evaluate.log" 2>&1 || fail "evaluate"
base=$(awk -F, 'NR == 2 {printf "%.12g", $3}' "$CSV")
plain=$(awk -F, 'NR > 1 {s += $3; n++} END {printf "%.12g", s / n}' "$TMP/evaluation.csv")
[ "$base" = "$plain" ] || fail "baseline mean $base, evaluate's $plain"
# every drop is (baseline - mean) / |baseline|, to the CSV's digits
awk -F, 'NR == 2 {b = $3} NR > 2 && b != 0 {d = (b - $3) / (b < 0 ? -b : b); if ((d - $5) ^ 2 > 1e-24) exit 1}' "$CSV" ||
  fail "a drop is not (baseline - mean) / |baseline|"
# the YAML: the draws of seed 3, kinematic (no friction, no drag)
YAML=$TMP/c1/transfer_card.yaml
grep -q '^  - name: reality_02$' "$YAML" || fail "no reality_02 in $YAML"
grep -q '^seed: 3 ' "$YAML" || fail "no seed 3 in $YAML"
[ "$(grep -c '^    friction_scale: 1$' "$YAML")" -eq 2 ] || fail "kinematic friction is not 1: $(cat "$YAML")"
[ "$(grep -c '^    drag_scale: 1$' "$YAML")" -eq 2 ] || fail "kinematic drag is not 1"

# --- one reality again, from the YAML ------------------------------------------------------------
"$BIN" transfer-card "$RUN" --reality reality_02 -o "$TMP/c1" >"$TMP/again.log" 2>&1 ||
  fail "--reality exited with $?"
ONE=$TMP/c1/transfer_card_reality_02.csv
[ "$(sed -n 3p "$ONE")" = "$(grep '^reality_02,' "$CSV")" ] ||
  fail "re-run: $(sed -n 3p "$ONE"), card: $(grep '^reality_02,' "$CSV")"
[ "$(sed -n 2p "$ONE")" = "$(sed -n 2p "$CSV")" ] || fail "re-run's baseline differs"
cmp -s "$CSV" "$TMP/c2/transfer_card.csv" || fail "--reality changed the card"

# --- bad input: exit 2, a message naming the flag or file, nothing written ------------------------
expect_refusal() {  # expect_refusal PATTERN ARGS...
  local pattern=$1
  shift
  "$BIN" transfer-card "$@" >"$TMP/bad.log" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || fail "transfer-card $* exited with $rc, expected 2: $(cat "$TMP/bad.log")"
  grep -q -- "$pattern" "$TMP/bad.log" || fail "transfer-card $*: no '$pattern' in: $(cat "$TMP/bad.log")"
}
expect_refusal "unknown flag --realities" "$RUN" --realities 3 -o "$TMP/bad1"
expect_refusal "pseudo-realities.*\[0, 100\]" "$RUN" --pseudo-realities 101 -o "$TMP/bad2"
expect_refusal "$TMP/nowhere" "$TMP/nowhere" -o "$TMP/bad3"
expect_refusal "reality_09.*it has: reality_01, reality_02" "$RUN" --reality reality_09 -o "$TMP/c1"
expect_refusal "transfer_card.yaml is missing" "$RUN" --reality reality_01 -o "$TMP/bad4"
cp -r "$RUN" "$TMP/corrupt"
echo "not a genome" >"$TMP/corrupt/best.txt"
expect_refusal "$TMP/corrupt/best.txt" "$TMP/corrupt" -o "$TMP/bad5"
for k in 1 2 3 4 5; do [ ! -e "$TMP/bad$k" ] || fail "a refused call made $TMP/bad$k"; done
[ ! -e "$TMP/corrupt/transfer_card.csv" ] || fail "a refused call wrote a card"
echo "PASS transfer_card_test"
