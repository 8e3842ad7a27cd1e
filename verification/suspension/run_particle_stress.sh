#!/usr/bin/env bash
# The particle stress of one neo-Hookean sphere in simple shear (lambda = 1, Stokes flow): its
# intrinsic viscosity [eta] = S_xz / (mu gammadot V) and normal-stress differences N1/phi =
# S_xx - S_zz, N2/phi = S_zz - S_yy (time.stress) at G = 0.0125 ... 0.2, by
#   - the immersed boundary (capsflow shear) in the 10a box on the grids GRIDS (n:refine pairs, the
#     icosahedral mesh refined with the grid), to t = 10;
#   - the immersed boundary in boxes of 10a, 15a, 20a at fixed spacings h = 10a/32 and 10a/64 (the
#     walls' and the periodic images' share of the 10a box's stresslet), to t = 10;
#   - the boundary integrals (capsflow bim: unbounded, no grid, no walls) on 642 nodes to t = 10 at a
#     step that falls with G (dt = 0.005 at G >= 0.1, 0.0025 at 0.025 and 0.05, 0.00125 at 0.0125),
#     a halved step over the start at G = 0.025 and 0.0125, and 2562 nodes at G = 0.1 to t = 10
#     (FINE=1: also G = 0.2, ~8 min more).
# One run at a time; a run whose summary.json says "completed" is skipped (RERUN=1 redoes it).
# About 26 min on one core (FINE=1: 9 min more). Runs in out/verification/suspension/particle_stress/
# ($VERIFICATION_OUT replaces out/verification). Then:
#   /usr/bin/python3 verification/suspension/particle_stress_table.py
#
#   bash verification/suspension/run_particle_stress.sh            # everything
#   PARTS="ib box" bash verification/suspension/run_particle_stress.sh   # only some parts (ib box bim dt fine)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
CF=${CF:-${1:-$root/build/apps/capsflow}}
OUTROOT=${VERIFICATION_OUT:-$root/out/verification}  # results go outside the source tree
OUT=${STRESS_OUT:-$OUTROOT/suspension/particle_stress}
THREADS=${THREADS:-1}
GS=${GS:-"0.0125 0.025 0.05 0.1 0.2"}
GRIDS=${GRIDS:-"32:2 48:3 64:3 96:4 128:4 160:5"}
PARTS=${PARTS:-"ib box bim dt fine"}
SCENE=$root/apps/scenes/sphere_nh_G0.1.toml
export OMP_NUM_THREADS=$THREADS
mkdir -p "$OUT"

done_run() {  # DIR: completed before (and not RERUN)
  [[ -f "$1/summary.json" ]] && grep -q '"completed"' "$1/summary.json" && [[ -z "${RERUN:-}" ]]
}
part() { [[ " $PARTS " == *" $1 "* ]]; }

ib() {  # DIR G n refine box
  local dir=$1
  if done_run "$dir"; then echo "have $dir"; return; fi
  echo "== IB G = $2, box $5 a, $3^3, refine $4"
  nice -n 10 "$CF" shear --overwrite "$SCENE" --set shell.G="$2" --set flow.n="$3" --set flow.box="$5" \
    --set capsule.refine="$4" --set time.stress=true --set time.t_end=10 --set time.output_every=0.1 \
    --set time.vtk_every=0 --threads "$THREADS" --out "$dir" --no-plot --quiet
}

bim() {  # G refine dt t_end
  local dir="$OUT/bim/g$1_r$2_dt$3_t$4"
  if done_run "$dir"; then echo "have $dir"; return; fi
  echo "== BIM G = $1, refine $2, dt $3, t_end $4"
  nice -n 10 "$CF" bim --overwrite "$SCENE" --set shell.G="$1" --set capsule.refine="$2" --set time.t_end="$4" \
    --set time.output_every=0.1 --dt "$3" --threads "$THREADS" --out "$dir" --no-plot --quiet
}

bim_dt() {  # the step for 642 nodes (the explicit limit falls like G)
  case $1 in
    0.0125) echo 0.00125 ;;
    0.025 | 0.05) echo 0.0025 ;;
    *) echo 0.005 ;;
  esac
}

if part ib; then
  for spec in $GRIDS; do
    n=${spec%:*} r=${spec#*:}
    for G in $GS; do ib "$OUT/ib/g${G}_n${n}_r${r}" "$G" "$n" "$r" 10; done
  done
fi
if part box; then  # fixed spacing, larger boxes: L = 10, 15, 20 a
  for G in $GS; do
    for spec in 32:2:10:32 32:2:15:48 32:2:20:64 64:3:10:64 64:3:15:96 64:3:20:128; do
      IFS=: read -r h r L n <<<"$spec"
      ib "$OUT/ib_box/g${G}_h${h}_box${L}" "$G" "$n" "$r" "$L"
    done
  done
fi
if part bim; then
  for G in $GS; do bim "$G" 2 "$(bim_dt "$G")" 10; done
fi
if part dt; then  # the step halved over the start
  bim 0.025 2 0.00125 2
  bim 0.0125 2 0.000625 1
fi
if part fine; then  # 2562 nodes
  bim 0.1 3 0.005 10
  if [[ -n "${FINE:-}" ]]; then bim 0.2 3 0.005 10; fi
fi
echo "runs in $OUT; table: /usr/bin/python3 verification/suspension/particle_stress_table.py"
