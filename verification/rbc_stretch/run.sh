#!/usr/bin/env bash
# The optical-tweezers stretching test of a red cell (capsflow stretch) with the standard parameters
# (R0 = 3.91 um, Gs = 5.3 uN/m, kappa = 2e-19 J, contact patch diameter 2 um, Skalak C = 100, the
# enclosed volume kept), 0 to 200 pN in 16 steps, on three meshes (octahedral refine 2, 3, 4: 128, 512,
# 2048 six-node elements' nodes as Loop control points), C = 1000 on the middle mesh, and the 6-node
# element on the two coarse meshes (it stalls); then the table against Mills et al. (2004). Then the
# direct bending (--bending direct: a membrane plus the Kirchhoff-Love bending energy of modulus
# kappa) on the same meshes, nu_b = 1 on refine 3 and 4, kappa / 4 and 4 kappa on refine 3, the
# membrane alone on refine 3 (it stalls), and the table of the two bending models side by side
# (bending_table.py). BENDING=0 skips these.
#   bash verification/rbc_stretch/run.sh [OUT]     (~25 min on one core; BENDING=0: ~5 min)
# OUT defaults to out/verification/rbc_stretch ($VERIFICATION_OUT replaces out/verification).
set -euo pipefail
cd "$(dirname "$0")/../.."
EXE=${CAPSFLOW:-build/apps/capsflow}
OUTROOT=${VERIFICATION_OUT:-out/verification}  # results go outside the source tree
OUT=${1:-$OUTROOT/rbc_stretch}
PY=${PYTHON:-/usr/bin/python3}
REFINES=${REFINES:-"2 3 4"}
NU1_REFINES=${NU1_REFINES:-"3 4"}  # direct bending with nu_b = 1
mkdir -p "$OUT"
run() {  # name [options]
  local name=$1; shift
  [ -f "$OUT/$name/stretch.json" ] && return
  "$EXE" stretch --steps 16 --force-max-pN 200 "$@" --out "$OUT/$name" > "$OUT/$name.log" 2>&1
}
for r in $REFINES; do run "refine$r" --refine "$r"; done
run refine3_C1000 --refine 3 --C 1000
run refine2_p2 --refine 2 --element p2 || true  # the 6-node element: stops where Newton stalls (exit 2)
run refine3_p2 --refine 3 --element p2 || true
"$PY" verification/rbc_stretch/table.py "$OUT"
[ "${BENDING:-1}" = 1 ] || exit 0
for r in $REFINES; do run "refine${r}_direct" --refine "$r" --bending direct; done
for r in $NU1_REFINES; do run "refine${r}_direct_nu1" --refine "$r" --bending direct --bending-poisson 1; done
for k in 5e-20 8e-19; do run "refine3_direct_k$k" --refine 3 --bending direct --kappa-J "$k"; done  # kappa / 4, 4 kappa
run refine3_membrane --refine 3 --membrane  # stalls (~6 min)
"$PY" verification/rbc_stretch/bending_table.py "$OUT"
