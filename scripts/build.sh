#!/usr/bin/env bash
# Configures and builds swarmsense (Release preset) after installing what is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
cmake --preset release
cmake --build --preset release
