#!/usr/bin/env bash
# Runs every test: the GoogleTest/CTest suite (unit, integration, validation-quick) and the
# checks that docs/plugins.md matches the plugins' declared parameters and that the C++
# sources are clang-formatted.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x build/bin/armando ]; then
  echo "test.sh: no build found; run scripts/setup.sh first" >&2
  exit 2
fi
cmake --build build -j "$(nproc)"
scripts/check_docs.sh
scripts/check_format.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
