#!/usr/bin/env bash
# Installs what is missing, then configures and builds the Release preset (build/release).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
