#!/usr/bin/env bash
# The README's main command: set up, build, and run the demo. Until the windowed demo
# exists this renders the built-in scene with the paper's cel shader (M = 4) headless and
# prints the PNG's path. Extra arguments go to celvk-render (see --help).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >&2
mkdir -p out
exec build/release/apps/celvk-render --out out/celvk-demo.png "$@"
