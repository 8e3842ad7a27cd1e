#!/usr/bin/env bash
# The main job: builds capsflow (installing what is missing) and runs the default case, leaving
# its results in ${OUT:-out/main}: the default capsule mesh (report + VTK) and the inflation
# benchmark of the shell (tables, CSV, JSON, plot).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-out/main}
CF="$BUILD_DIR/apps/capsflow"
mkdir -p "$OUT"
"$CF" mesh --shape sphere --base icosa --refine 4 --out "$OUT/sphere.vtu"
"$CF" inflate --meshes 128,512,2048 --out "$OUT/inflation"
echo "main job: results in $OUT (sphere.vtu, inflation/inflation.png)"
