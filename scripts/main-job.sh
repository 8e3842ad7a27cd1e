#!/usr/bin/env bash
# The main job: builds capsflow (installing what is missing) and runs the default case, leaving
# its results in ${OUT:-out/main}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-out/main}
mkdir -p "$OUT"
"$BUILD_DIR"/apps/capsflow mesh --shape sphere --base icosa --refine 4 --out "$OUT/sphere.vtu"
echo "main job: results in $OUT"
