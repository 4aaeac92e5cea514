#!/usr/bin/env bash
# The hostile-input corpus (tests/hostile/corpus.tsv, about 200 cases): every hostile file,
# flag or damaged run gets its expected exit code and message, no internal error text, and
# nothing written. Arguments: the swarmsense binary and the source folder.
set -euo pipefail
exec python3 "$2/tests/hostile/run_corpus.py" "$1" "$2"
