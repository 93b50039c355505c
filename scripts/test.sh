#!/usr/bin/env bash
# Runs every test: the GoogleTest/CTest suite (unit, integration, validation-quick) and the
# check that docs/plugins.md matches the plugins' declared parameters.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x build/bin/armando ]; then
  echo "test.sh: no build found; run scripts/setup.sh first" >&2
  exit 2
fi
cmake --build build -j "$(nproc)"
scripts/check_docs.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
