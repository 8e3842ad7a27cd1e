#!/usr/bin/env bash
# Where the variable-viscosity solve's iterations come from: the relative residual of the warm start
# (the extrapolated previous solutions) and the Krylov iterations per solve, against the time step.
#   bash verification/viscosity/run_warm_start.sh [BUILD_DIR] [OUT_DIR]
# The main job's case at lambda = 5 (G = 0.1 sphere, 64^3 / 2562 nodes, midpoint), to t = 6: fixed
# steps dt = 0.04, 0.02, 0.01 and the default adaptive step (tolerance 1e-3). Reads each run's
# summary.json ("cost": "viscous"); writes OUT_DIR/warm_start.{csv,json,txt} and prints the table.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
out="${2:-${VERIFICATION_OUT:-$root/out/verification}/viscosity/warm_start}"
cf="$build/apps/capsflow"
mkdir -p "$out/runs"
common=(--set flow.n=64 --set capsule.refine=3 --set flow.lambda=5 --set time.t_end=6 --set time.vtk_every=0)
run() {  # label, args...
  local label=$1
  shift
  "$cf" shear "$root/apps/scenes/sphere_nh_G0.1.toml" "${common[@]}" "$@" --out "$out/runs/$label" --overwrite \
    --quiet --no-plot > /dev/null
}
for dt in 0.04 0.02 0.01; do run "fixed_dt$dt" --set time.adaptive=false --set time.dt=$dt; done
run adaptive
python3 "$here/warm_start_table.py" "$out"
