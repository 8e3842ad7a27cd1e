#!/usr/bin/env bash
# Fig. 3: neo-Hookean sphere, lambda = 1, G = 0.1 at Re = 0.01, 0.1, 1, 10: D(t), theta(t).
# Two paths: the paper's scheme (projection/ADI, AB2, implicit midpoint by JFNK, dt = 0.02) and
# the fast path (exact per-mode unsteady solve, adaptive explicit midpoint); Re = 0 is the steady
# Stokes limit. Compared with Ramanujan & Pozrikidis 1998 (G = 0.1, Stokes).
#   bash verification/paper/fig03.sh          # 64^3, 2562 nodes, t = 12
#   QUICK=1 bash verification/paper/fig03.sh  # 32^3, 642 nodes, t = 3
source "$(dirname "$0")/common.sh"
T=$(tq 3 12)
run sph_G0.1_Re0 sphere_nh.toml "$T" --set shell.G=0.1
# The step controller does not see the advective stability limit of AB2: at Re = 10 it grew dt to
# 0.11 (CFL 3.4 at the wall speed 5, h = 0.156) and the run went unstable at t = 4.3 (a marker
# thrown to the wall). Capped at the paper's dt = 0.02 (CFL 0.64) there.
for Re in $(tq "0.01 10" "0.01 0.1 1 10"); do
  cap=()
  # the explicit (AB2) advection's stability is not part of the error control: at Re = 1 on 96^3
  # the adaptive steps (mean 0.06) let it blow up at t = 8.8; dt_max = 0.02 holds on every grid run
  { [ "$Re" = 10 ] || [ "$Re" = 1 ]; } && cap=(--set time.dt_max=0.02)
  run sph_G0.1_Re${Re}_fast sphere_nh.toml "$T" --set shell.G=0.1 --set flow.Re=$Re "${cap[@]}"
done
for Re in $(tq "0.01" "0.01 0.1 1 10"); do
  run sph_G0.1_Re${Re}_paper sphere_nh.toml "$T" --set shell.G=0.1 --set flow.Re=$Re --set flow.scheme='"paper"' \
    --set time.integrator='"jfnk"' --set time.adaptive=false --set time.dt=0.02
done
plot fig03
