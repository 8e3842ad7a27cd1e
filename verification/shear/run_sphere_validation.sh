#!/usr/bin/env bash
# Spherical neo-Hookean capsule, lambda = 1, Stokes flow (paper Fig. 4 and Fig. 2):
#  * steady D_xz and theta at G = 0.0125 ... 0.2 on one resolution (GRID, REFINE);
#  * grid refinement at G = 0.2 (32^3 ... 96^3; with WITH_FINE=1 also the paper's 128^3 and 160^3,
#    ~12 min) and at G = 0.0125 (32^3 ... 96^3) with matched meshes.
# Writes verification/results/shear/<case>/ run directories, then the table and figures
# (sphere_validation.{csv,json,png}) via verification/plots/plot_sphere_validation.py.
#   bash verification/shear/run_sphere_validation.sh [capsflow] [quick]
set -euo pipefail
cd "$(dirname "$0")/../.."
CF=${1:-build/apps/capsflow}
MODE=${2:-full}
R=verification/results/shear
mkdir -p "$R"
scene() {  # name G n refine dt t_end [base]
  cat > "$R/$1.toml" <<TOML
[capsule]
shape = "sphere"
base = "${7:-icosa}"
refine = $4
[shell]
law = "neo-hookean"
G = $2
thickness = 0.02
[flow]
lambda = 1.0
n = $3
box = 10.0
[time]
integrator = "jfnk"
dt = $5
t_end = $6
output_every = 0.1
vtk_every = 0
TOML
}
run() {
  scene "$@"
  echo "== $1"
  "$CF" shear "$R/$1.toml" --out "$R/$1" -q --no-plot | tee "$R/$1.txt"
}
T=${T_END:-10}
if [ "$MODE" = quick ]; then
  run g0.1_n32 0.1 32 2 0.02 4
else
  for G in 0.025 0.05 0.1 0.2; do run "g${G}_n32" "$G" 32 2 0.02 "$T"; done
  GRIDS="48:3 64:3"
  [ "${WITH_96:-1}" = 1 ] && GRIDS="$GRIDS 96:4"
  for spec in $GRIDS; do
    n=${spec%:*} k=${spec#*:}
    for G in 0.025 0.05 0.1; do run "g${G}_n$n" "$G" "$n" "$k" 0.02 6; done
    run "g0.2_n$n" 0.2 "$n" "$k" 0.02 "$T"
  done
  # small G: refinement to t = 4 (steady by then; longer runs only accumulate the leak)
  run g0.0125_n32 0.0125 32 2 0.02 4
  for spec in $GRIDS; do run "g0.0125_n${spec%:*}" 0.0125 "${spec%:*}" "${spec#*:}" 0.02 4; done
  # the paper's finer grids (Fig. 2): 128^3 / 16386 nodes, 160^3 / 40962 nodes, dt = 0.04, t = 8
  if [ "${WITH_FINE:-0}" = 1 ]; then
    run g0.2_n128 0.2 128 5 0.04 8 octa
    run g0.2_n160 0.2 160 5 0.04 8
  fi
fi
/usr/bin/python3 verification/plots/plot_sphere_validation.py "$R" | tee "$R/sphere_validation.txt" || echo "note: plotting failed"
