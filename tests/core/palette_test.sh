#!/usr/bin/env bash
# One palette for the video, the viewer and the report (palette_test.py): src/core/palette.h
# against report/palette.py, the models' body colours, and the palette JSON of a viewer page
# that `swarmsense view` writes for a tiny experiment-A run (6 genomes, 1 generation, 20 steps).
#
#   bash palette_test.sh SWARMSENSE_BINARY SOURCE_DIR
set -u

. "$(dirname "${BASH_SOURCE[0]}")/../lib.sh"
start_test "$@"

"$BIN" evolve "$SRC/configs/foraging/dynamic.yaml" --population 6 --generations 1 --samples 1 \
  --steps 20 --threads 1 --out "$TMP/a" >"$TMP/evolve.log" 2>&1 || fail "evolve: $(cat "$TMP/evolve.log")"
"$BIN" view "$TMP/a" -o "$TMP/page.html" >"$TMP/view.log" 2>&1 || fail "view: $(cat "$TMP/view.log")"
/usr/bin/python3 "$SRC/tests/core/palette_test.py" "$SRC" "$TMP/page.html" || fail "see above"
