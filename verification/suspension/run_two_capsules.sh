#!/usr/bin/env bash
# Two equal neo-Hookean spheres crossing in simple shear (lambda = 1, Stokes flow; the scene
# apps/scenes/two_capsules_shear.toml: G = 0.05, no pre-inflation, initial offsets dx0 = x1 - x0 = -4a
# along the flow and dz0 = z1 - z0 = 0.5a across it, in one shear plane): the relative trajectory
# dz(dx) and the net cross-stream shift after the crossing, by
#   - the boundary integrals (capsflow bim: unbounded), 642 nodes per capsule, dt = 0.004, to t = 18;
#     the same with dt = 0.002 to t = 9 (through the crossing), with the near-field rules' radius
#     doubled (--near-factor 6) to t = 6.5 (the closest approach), and from dx0 = -8a (the published
#     case's start) to t = 26;
#   - the immersed boundary (capsflow shear) in a box 20a x 10a x 20a (periodic in x and y, walls at
#     z = +-10a) on the grids h = 10a/32 (642 nodes), 10a/48, 10a/64 (2562), 10a/96 (10242), to t = 18;
#   - the immersed boundary at h = 10a/48 in other boxes: the scene's own 10a cube, 40 x 10 x 20,
#     20 x 10 x 40, 40 x 20 x 40 (the periodic images' and the walls' share);
#   - the immersed boundary at h = 10a/48 from the start dx0 = -8a, boxes 40 x 10 x 20 and
#     40 x 20 x 40, to t = 26;
#   - the immersed boundary at h = 10a/48, box 20 x 10 x 20, at G = 0.025 and 0.1 (how much the
#     trajectory depends on the capillary number, which the published case does not confirm), and with
#     the contact repulsion's range halved (flow.contact_range = 1).
# One run at a time; a run whose summary.json says "completed" is skipped (RERUN=1 redoes it).
# About 47 min on one core (the BIM 45 of it). Runs and their scenes in
# out/verification/suspension/two_capsules/ ($VERIFICATION_OUT replaces out/verification). Then:
#   /usr/bin/python3 verification/suspension/two_capsules_table.py
#
#   PARTS="ib box" bash verification/suspension/run_two_capsules.sh   # only some parts (bim ib box start G contact)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
CF=${CF:-${1:-$root/build/apps/capsflow}}
OUTROOT=${VERIFICATION_OUT:-$root/out/verification}  # results go outside the source tree
OUT=${TWO_OUT:-$OUTROOT/suspension/two_capsules}
THREADS=${THREADS:-1}
PARTS=${PARTS:-"bim ib box start G contact"}
export OMP_NUM_THREADS=$THREADS
mkdir -p "$OUT/scenes"

done_run() {  # DIR: completed before (and not RERUN)
  [[ -f "$1/summary.json" ]] && grep -q '"completed"' "$1/summary.json" && [[ -z "${RERUN:-}" ]]
}
part() { [[ " $PARTS " == *" $1 "* ]]; }

# ib NAME G cells-per-10a refine lx ly lz dx0 t_end [--set ...]: write the scene (the two capsules
# about the box centre, offsets dx0 and 0.5a), run it
ib() {
  local name=$1 G=$2 hn=$3 r=$4 lx=$5 ly=$6 lz=$7 dx0=$8 T=$9
  local extra=("${@:10}")
  local dir="$OUT/ib/$name" scene="$OUT/scenes/$name.toml"
  if done_run "$dir"; then echo "have $dir"; return; fi
  local nx=$((hn * lx / 10)) ny=$((hn * ly / 10)) nz=$((hn * lz / 10))
  /usr/bin/python3 - "$scene" "$G" "$r" "$lx" "$ly" "$lz" "$nx" "$ny" "$nz" "$dx0" "$T" <<'PY'
import sys
scene, G, r, lx, ly, lz, nx, ny, nz, dx0, T = sys.argv[1:]
cx, cy, half = float(lx) / 2, float(ly) / 2, -float(dx0) / 2
caps = "".join(f"""
[[capsule]]
shape = "sphere"
base = "icosa"
refine = {r}
center = [{x:g}, {cy:g}, {z:g}]
""" for x, z in ((cx + half, -0.25), (cx - half, 0.25)))
open(scene, "w").write(f"""# written by verification/suspension/run_two_capsules.sh: body 1 starts {-float(dx0):g}a upstream and 0.5a above body 0
[shell]
law = "neo-hookean"
G = {G}
thickness = 0.02
{caps}
[flow]
lambda = 1.0
Re = 0.0
nx = {nx}
ny = {ny}
nz = {nz}
lx = {lx}
ly = {ly}
lz = {lz}

[time]
integrator = "rk2"
adaptive = true
tolerance = 1e-3
dt = 0.01
t_end = {T}
output_every = 0.1
vtk_every = 0
""")
PY
  echo "== IB $name: G = $G, ${nx}x${ny}x${nz} cells, box ${lx}x${ly}x${lz} a, refine $r, dx0 = $dx0, t_end $T ${extra[*]}"
  nice -n 10 "$CF" shear --overwrite "$scene" --threads "$THREADS" --out "$dir" --no-plot --quiet "${extra[@]}"
}

bim() {  # NAME dt t_end [--set ...]: the scene by boundary integrals
  local dir="$OUT/bim/$1" dt=$2 T=$3
  local extra=("${@:4}")
  if done_run "$dir"; then echo "have $dir"; return; fi
  echo "== BIM $1: 642 nodes per capsule, dt $dt, t_end $T ${extra[*]}"
  nice -n 10 "$CF" bim --overwrite "$root/apps/scenes/two_capsules_shear.toml" --set time.t_end="$T" \
    --set time.output_every=0.1 --dt "$dt" --threads "$THREADS" --out "$dir" --no-plot --quiet "${extra[@]}"
}

if part bim; then
  bim r2_dt0.004_t18 0.004 18
  bim r2_dt0.002_t9 0.002 9  # the step halved through the crossing
  bim r2_dt0.004_t6.5_nf6 0.004 6.5 --near-factor 6  # the quadrature: near-field rules within 6 element diameters
  bim r2_dt0.004_t26_dx8 0.004 26 --set 'capsule[0].center=[9,5,-0.25]' --set 'capsule[1].center=[1,5,0.25]'
fi
if part ib; then  # the grid sequence in the 20 x 10 x 20 box
  for spec in 32:2 48:3 64:3 96:4; do
    hn=${spec%:*} r=${spec#*:}
    ib "g0.05_h${hn}_box20x10x20" 0.05 "$hn" "$r" 20 10 20 -4 18
  done
fi
if part box; then  # the box at h = 10a/48
  for b in 10:10:10 40:10:20 20:10:40 40:20:40; do
    IFS=: read -r lx ly lz <<<"$b"
    ib "g0.05_h48_box${lx}x${ly}x${lz}" 0.05 48 3 "$lx" "$ly" "$lz" -4 18
  done
fi
if part start; then  # the published case's start, 8a upstream
  ib "g0.05_h48_box40x10x20_dx8" 0.05 48 3 40 10 20 -8 26
  ib "g0.05_h48_box40x20x40_dx8" 0.05 48 3 40 20 40 -8 26
fi
if part G; then
  for G in 0.025 0.1; do ib "g${G}_h48_box20x10x20" "$G" 48 3 20 10 20 -4 18; done
fi
if part contact; then
  ib "g0.05_h48_box20x10x20_contact1" 0.05 48 3 20 10 20 -4 18 --set flow.contact_range=1
fi
echo "runs in $OUT; table: /usr/bin/python3 verification/suspension/two_capsules_table.py"
