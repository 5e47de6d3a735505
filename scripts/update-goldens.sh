#!/usr/bin/env bash
# Regenerates every golden image in tests/golden from the current build (Release preset).
# A golden changes only in a commit that says why: review the new PNGs before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release >/dev/null
cmake --build --preset release
CELVK_UPDATE_GOLDENS=1 ctest --test-dir build/release -L gpu -R '^single\..*Golden' --output-on-failure
git status --short tests/golden
