#!/usr/bin/env bash
# make bounds: rewrites the error-bound suite's bounds files (tests/bounds/expected/*.json) from
# fresh renders, on purpose — the test suite never does. Prints the per-quantity old -> new table
# (with the verdict the old limits give the new value) and the git diff --stat of the files.
# Usage: scripts/regenerate-bounds.sh BUILD_DIR. Review the diff, then commit it with the reason.
set -euo pipefail
build="$1"
cd "$(dirname "$0")/.."
cmake --build "$build" --target glassbench bounds_regenerate -j "$(nproc)" > /dev/null
"$build/tests/bounds/bounds_regenerate" "$PWD/tests/bounds"
echo
git diff --stat -- tests/bounds/expected
git status --short --untracked-files=all -- tests/bounds/expected | grep -v '^ M' || true
