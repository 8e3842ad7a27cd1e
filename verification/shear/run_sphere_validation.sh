#!/usr/bin/env bash
# Spherical neo-Hookean capsule, lambda = 1, Stokes flow (paper Fig. 4 and Fig. 2):
#  * steady D_xz and theta at G = 0.0125 ... 0.2 on one resolution (GRID, REFINE);
#  * grid refinement at G = 0.2 with matched meshes.
# Writes verification/results/shear/<case>/ run directories, then the table and figures
# (sphere_validation.{csv,json,png}) via verification/plots/plot_sphere_validation.py.
#   bash verification/shear/run_sphere_validation.sh [capsflow] [quick]
set -euo pipefail
cd "$(dirname "$0")/../.."
CF=${1:-build/apps/capsflow}
MODE=${2:-full}
R=verification/results/shear
mkdir -p "$R"
scene() {  # name G n refine dt t_end
  cat > "$R/$1.toml" <<TOML
[capsule]
shape = "sphere"
base = "icosa"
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
  for G in 0.0125 0.025 0.05 0.1 0.2; do run "g${G}_n32" "$G" 32 2 0.02 "$T"; done
  run g0.2_n48 0.2 48 3 0.02 "$T"
  run g0.2_n64 0.2 64 3 0.02 "$T"
  for G in 0.025 0.05 0.1; do run "g${G}_n64" "$G" 64 3 0.02 6; done
  run g0.0125_n48 0.0125 48 3 0.02 4
  run g0.0125_n64 0.0125 64 3 0.02 4
  [ "${WITH_96:-1}" = 1 ] && run g0.2_n96 0.2 96 4 0.02 "$T"
fi
/usr/bin/python3 verification/plots/plot_sphere_validation.py "$R" || echo "note: plotting failed"
