#!/usr/bin/env bash
# The main job: builds capsflow (installing what is missing) and runs the default capsule case —
# a neo-Hookean spherical capsule in simple shear, lambda = 1, Stokes flow, G = 0.1, on a 32^3 grid
# with 642 shell nodes to t = 10 (about 10 s on 2 cores). Results in ${OUT:-out/main}:
# timeseries.csv, summary.json, snapshots + capsule.pvd (ParaView), shear.png (D and theta vs time
# with the published values), checkpoint.bin.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
BUILD_DIR=${BUILD_DIR:-build}
OUT=${OUT:-out/main}
"$BUILD_DIR"/apps/capsflow shear apps/scenes/sphere_nh_G0.1.toml --out "$OUT"
echo "main job: results in $OUT (shear.png, timeseries.csv, summary.json, capsule.pvd)"
