#!/usr/bin/env bash
# The README's test command: set up, build, and run the whole suite (unit, GPU on
# lavapipe with the validation layer, command line). Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --preset release "$@"
