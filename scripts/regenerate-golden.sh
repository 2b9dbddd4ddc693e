#!/usr/bin/env bash
# Regenerates golden files: runs each golden test's command and reports each
# golden file as unchanged, within tolerance (kept) or changed (rewritten, with
# what changed), compare-outputs deciding (tests/README.md).
#   scripts/regenerate-golden.sh [BUILD_DIR [TEST_REGEX]]
#     BUILD_DIR   default: build
#     TEST_REGEX  ctest -R expression, e.g. '^sample-surface\.' (default: every golden test)
# Then look at every changed file (the list printed at the end, with its
# differences; inspect NEW) before you commit it: a golden file is a claim.
set -euo pipefail
build_dir="${1:-build}"
TOUCHGRASP_REGENERATE_ONLY="${2:-}" cmake --build "$build_dir" --target regenerate-golden
