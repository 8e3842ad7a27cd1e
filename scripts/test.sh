#!/usr/bin/env bash
# Builds capsflow (installing what is missing) and runs the whole test suite with ctest:
# unit and property tests, plus the reduced-size verification runs (label "verification").
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
BUILD_DIR=${BUILD_DIR:-build}
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" ${CTEST_ARGS:-}
