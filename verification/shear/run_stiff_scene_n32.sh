#!/usr/bin/env bash
# The stiff scene's cheap check (issue 13) at 32^3 / 642 nodes: G = 0.001, where the adaptive explicit
# midpoint step is stability-bound (dt = 0.0070 at tolerance 1e-3, 0.0068 at 1e-4). The candidates of
# run_stiff_scene.sh, and two diagnostics with the exact IB mobility M (assembled column by column,
# 3N = 1926 fluid solves per refresh; the table also gives the solves without them):
#   rosenbrock_exact  the ROS2 W-method with W = I + gamma dt M K (the best a mobility model can do there)
#   jfnk_exact        the implicit midpoint preconditioned by I + (dt/2) M K (the fewest Krylov iterations)
#   rosenbrock3_exact the third-order ROS34PW2 W-method with W = I + gamma dt M K (4 solves per step)
# and the candidate they point to (no fluid solves in W):
#   rosenbrock3_stokeslet  ROS34PW2 with W = I + gamma dt M_s K, M_s the free-space regularised-Stokeslet
#                     mobility of the markers, its blob matched to the measured IB self-mobility (9 solves, once)
# and the exact mobility's spectrum against the local and Stokeslet models (mobility_spectrum.{txt,csv,json,png}).
#   nice -n 10 bash verification/shear/run_stiff_scene_n32.sh [OUT]
set -euo pipefail
cd "$(dirname "$0")/../.."
EXE=${CAPSFLOW:-build/apps/capsflow}
OUT=${1:-verification/results/shear/stiff_scene_n32}
PY=${PYTHON:-/usr/bin/python3}
mkdir -p "$OUT"
base=(apps/scenes/sphere_nh_G0.1.toml --set flow.n=32 --set capsule.refine=2 --set shell.G=0.001
      --set time.t_end=1 --set time.vtk_every=0 --set time.output_every=0.1)
source verification/shear/stiff_scene_common.sh
fixed() { echo --set time.adaptive=false --set time.dt=$1; }
run reference --set 'time.integrator="rk2"' $(fixed 0.001)
run rk2_adaptive_1e-3 --set 'time.integrator="rk2"' --set time.adaptive=true --set time.tolerance=1e-3
run rk2_adaptive_1e-4 --set 'time.integrator="rk2"' --set time.adaptive=true --set time.tolerance=1e-4
for k in jfnk preconditioned jfnk_local; do run ${k}_dt0.02 --set "time.integrator=\"$k\"" $(fixed 0.02); done
run jfnk_exact_dt0.02 --set 'time.integrator="jfnk_exact"' $(fixed 0.02) --set time.refresh_every=10
for dt in 0.01 0.02 0.04 0.05; do run rosenbrock_dt$dt --set 'time.integrator="rosenbrock"' $(fixed $dt); done
run rosenbrock_exact_dt0.02 --set 'time.integrator="rosenbrock_exact"' $(fixed 0.02) --set time.refresh_every=10
run rosenbrock_exact_dt0.05 --set 'time.integrator="rosenbrock_exact"' $(fixed 0.05) --set time.refresh_every=10
run rosenbrock_exact_every_dt0.05 --set 'time.integrator="rosenbrock_exact"' $(fixed 0.05) --set time.refresh_every=1
for dt in 0.05 0.1; do  # third order (ROS34PW2), exact M refreshed every step
  run rosenbrock3_exact_every_dt$dt --set 'time.integrator="rosenbrock3_exact"' $(fixed $dt) --set time.refresh_every=1
done
# the same with M (and K) frozen at t = 0 for the whole run (one assembly)
run rosenbrock3_exact_frozen_dt0.05 --set 'time.integrator="rosenbrock3_exact"' $(fixed 0.05) --set time.refresh_every=1000
run rosenbrock3_exact_frozen_dt0.1 --set 'time.integrator="rosenbrock3_exact"' $(fixed 0.1) --set time.refresh_every=1000
# the second-order Runge-Kutta-Chebyshev method (explicit, s solves per step, s from the spectral radius)
run rkc_adaptive_1e-3 --set 'time.integrator="rkc"' --set time.adaptive=true --set time.tolerance=1e-3
run rkc_adaptive_1e-4 --set 'time.integrator="rkc"' --set time.adaptive=true --set time.tolerance=1e-4
run rkc_adaptive_1e-5 --set 'time.integrator="rkc"' --set time.adaptive=true --set time.tolerance=1e-5
run rkc_adaptive_1e-6 --set 'time.integrator="rkc"' --set time.adaptive=true --set time.tolerance=1e-6
for dt in 0.02 0.05 0.1; do
  run rkc_dt$dt --set 'time.integrator="rkc"' --set time.adaptive=false --set time.dt=$dt
done
# the regularised-Stokeslet model in W, rebuilt every step (fixed steps; adaptive from dt = 0.01, which
# resolves the initial transient, D = 0 -> 0.0071 by t = 0.1)
for dt in 0.02 0.05 0.0625 0.08 0.1; do
  run rosenbrock3_stokeslet_dt$dt --set 'time.integrator="rosenbrock3_stokeslet"' $(fixed $dt) --set time.refresh_every=1
done
for tol in 1e-3 1e-4 1e-5; do
  run rosenbrock3_stokeslet_adaptive_$tol --set 'time.integrator="rosenbrock3_stokeslet"' --set time.adaptive=true \
    --set time.tolerance=$tol --set time.dt=0.01 --set time.refresh_every=1
done
"$PY" verification/shear/stiff_scene_table.py "$OUT" "32^3 / 642, G = 0.001"
# the exact mobility on the stiff modes against the local model (coupling/tests/test_mobility_spectrum.cpp)
[ -f "$OUT/mobility_spectrum.json" ] || CAPSFLOW_SPECTRUM="32 2 0.001" CAPSFLOW_SPECTRUM_OUT="$OUT" \
  "${SPECTRUM:-build/coupling/coupling_spectrum}" > "$OUT/mobility_spectrum.txt" 2>&1 || echo "  spectrum: exit $?"
grep -A12 "^mobility spectrum" "$OUT/mobility_spectrum.txt" || true
"$PY" verification/shear/plot_mobility_spectrum.py "$OUT"
