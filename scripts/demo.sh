#!/usr/bin/env bash
# The README's main command: set up, build, and run celvk-demo, the paper's Scene in a
# window (keys: see --help). Without a display it renders the compare figure (gouraud | cel
# at M = 4) headless to out/celvk-demo.png and prints the path. Extra arguments go to
# celvk-demo, e.g. scripts/demo.sh --model ../shared/assets/Venus/venus.gltf --outline
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >&2
mkdir -p out
exec build/release/apps/celvk-demo --out out/celvk-demo.png --screenshot-dir out "$@"
