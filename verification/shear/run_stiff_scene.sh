#!/usr/bin/env bash
# The stiff scene of issue 13: a nearly rigid neo-Hookean sphere (G = 0.002, h = 0.02) in shear on
# 64^3 / 2562 nodes to t = 1, where the explicit step is bound by stability, not accuracy (the
# adaptive midpoint rule takes dt = 0.0062 at tolerance 1e-3 and 0.0061 at 1e-4). Explicit and
# implicit updates side by side against a reference (midpoint rule, dt = 0.001):
#   nice -n 10 bash verification/shear/run_stiff_scene.sh [OUT]
# -> OUT/<config>/summary.json and OUT/stiff_scene.{txt,csv,json} (stiff_scene_table.py).
set -euo pipefail
cd "$(dirname "$0")/../.."
EXE=${CAPSFLOW:-build/apps/capsflow}
OUT=${1:-verification/results/shear/stiff_scene}
PY=${PYTHON:-/usr/bin/python3}
mkdir -p "$OUT"
base=(apps/scenes/sphere_nh_G0.1.toml --set flow.n=64 --set capsule.refine=3 --set shell.G=0.002
      --set time.t_end=1 --set time.vtk_every=0 --set time.output_every=0.1)
source verification/shear/stiff_scene_common.sh
run reference --set 'time.integrator="rk2"' --set time.adaptive=false --set time.dt=0.001
run rk2_adaptive_1e-3 --set 'time.integrator="rk2"' --set time.adaptive=true --set time.tolerance=1e-3
run rk2_adaptive_1e-4 --set 'time.integrator="rk2"' --set time.adaptive=true --set time.tolerance=1e-4
run rk2_dt0.006 --set 'time.integrator="rk2"' --set time.adaptive=false --set time.dt=0.006
run euler_dt0.003 --set 'time.integrator="euler"' --set time.adaptive=false --set time.dt=0.003
for dt in 0.02 0.05 0.1; do
  run jfnk_dt$dt --set 'time.integrator="jfnk"' --set time.adaptive=false --set time.dt=$dt
  run preconditioned_dt$dt --set 'time.integrator="preconditioned"' --set time.adaptive=false --set time.dt=$dt
done
run jfnk_adaptive_1e-3 --set 'time.integrator="jfnk"' --set time.adaptive=true --set time.tolerance=1e-3
# issue 13's candidates: the implicit midpoint preconditioned by the local (kernel-overlap) mobility,
# and the linearly implicit ROS2 W-method with it (coupling/integrators.hpp)
run jfnk_local_dt0.02 --set 'time.integrator="jfnk_local"' --set time.adaptive=false --set time.dt=0.02
for dt in 0.01 0.02 0.04; do
  run rosenbrock_dt$dt --set 'time.integrator="rosenbrock"' --set time.adaptive=false --set time.dt=$dt
done
# the second-order Runge-Kutta-Chebyshev method (explicit, s solves per step, s from the spectral radius)
run rkc_adaptive_1e-3 --set 'time.integrator="rkc"' --set time.adaptive=true --set time.tolerance=1e-3
run rkc_adaptive_1e-4 --set 'time.integrator="rkc"' --set time.adaptive=true --set time.tolerance=1e-4
run rkc_adaptive_1e-5 --set 'time.integrator="rkc"' --set time.adaptive=true --set time.tolerance=1e-5
run rkc_adaptive_1e-6 --set 'time.integrator="rkc"' --set time.adaptive=true --set time.tolerance=1e-6
for eps in 0.5 1 2 5; do  # stronger damping than the RKC code's 2/13 (fewer stiff transients left, more stages)
  for tol in 1e-3 1e-4; do
    run rkc_damping${eps}_adaptive_$tol --set 'time.integrator="rkc"' --set time.adaptive=true --set time.tolerance=$tol \
      --set time.rkc_damping=$eps
  done
done
for dt in 0.02 0.05; do
  run rkc_dt$dt --set 'time.integrator="rkc"' --set time.adaptive=false --set time.dt=$dt
done
# the third-order ROS34PW2 W-method with the dense regularised-Stokeslet mobility M_s in W (rebuilt and
# factorised dense every step: LU of 7686 unknowns; run_stiff_scene_n32.sh has the 32^3 series)
for dt in 0.1 0.05 0.025; do
  run rosenbrock3_stokeslet_dt$dt --set 'time.integrator="rosenbrock3_stokeslet"' --set time.adaptive=false --set time.dt=$dt \
    --set time.refresh_every=1
done
run rosenbrock3_stokeslet_adaptive_1e-4 --set 'time.integrator="rosenbrock3_stokeslet"' --set time.adaptive=true \
  --set time.tolerance=1e-4 --set time.dt=0.01 --set time.refresh_every=1
"$PY" verification/shear/stiff_scene_table.py "$OUT" "64^3 / 2562, G = 0.002"
