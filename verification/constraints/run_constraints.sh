#!/usr/bin/env bash
# Global area and volume constraints (shell.area_constraint, shell.volume_constraint) in shear runs:
# what they hold and what they cost. The main job's G = 0.1 neo-Hookean sphere on 32^3 / 642 nodes,
# adaptive midpoint (tolerance 1e-3), to t = 10:
#   area:   k_A = 0, 1, 10, 100, 1000 (in units of E h): the largest |A/A0 - 1|, the final D (a sphere at
#           fixed volume cannot deform without gaining area: D must fall as k_A grows), steps, wall;
#   volume: the paper's 3-point kernel (which leaks volume) with k_V = 0, 10, 100, 1000, 10000 (E h / a): the
#           largest |V/V0 - 1|, D, steps, wall.
#   bash verification/constraints/run_constraints.sh [BUILD_DIR] [OUT_DIR]
# Writes OUT_DIR/constraints.{csv,json,txt,png}.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
out="${2:-${VERIFICATION_OUT:-$root/out/verification}/constraints}"
cf="$build/apps/capsflow"
mkdir -p "$out/runs"
common=(--set flow.n=32 --set capsule.refine=2 --set time.t_end=10 --set time.vtk_every=0)
run() {  # label, args...
  local label=$1
  shift
  "$cf" shear "$root/apps/scenes/sphere_nh_G0.1.toml" "${common[@]}" "$@" --out "$out/runs/$label" --overwrite \
    --quiet --no-plot > /dev/null
}
for k in 0 1 10 100 1000; do run "area_k$k" --set shell.area_constraint=$k; done
for k in 0 10 100 1000 10000; do run "volume_roma3_k$k" --set 'flow.kernel="roma3"' --set shell.volume_constraint=$k; done
/usr/bin/python3 "$here/constraints_table.py" "$out"
