#!/usr/bin/env bash
# docs/plugins.md is generated from the declared parameters; fail when it is stale.
#   scripts/check_docs.sh --update   regenerate it
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
build/bin/armando describe --all --markdown > "$tmp"
if [ "${1:-}" = "--update" ]; then
  cp "$tmp" docs/plugins.md
  echo "docs/plugins.md updated"
  exit 0
fi
if ! diff -u docs/plugins.md "$tmp" > /dev/null; then
  diff -u docs/plugins.md "$tmp" | head -40 >&2 || true
  echo "docs/plugins.md is out of date: run scripts/check_docs.sh --update" >&2
  exit 1
fi
echo "docs/plugins.md is current"
