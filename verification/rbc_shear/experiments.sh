#!/usr/bin/env bash
# The red cell of apps/scenes/rbc_shear.toml against the rheoscope experiments
# (verification/reference/):
#   ttf_<rate>       in the 28.9 mPa s dextran of Fischer & Korzeniewski 2015 at 15, 30, 60, 120 1/s:
#                    the tank-treading frequency f / gammadot against theirs
#   thr<mu>_<rate>   in media of 10.7, 23.9 and 31 mPa s over shear rates that bracket the measured
#                    tumbling <-> tank-treading threshold stresses (Fischer & Korzeniewski 2013,
#                    Abkarian et al. 2007): the motion against the shear stress mu_out * gammadot
#   ttf_<rate>_fine  30 and 120 1/s on 48^3 cells and 2562 markers (the resolution check), and
#   thr<mu>_<rate>_fine  the threshold runs at 23.9 and 31 mPa s near the brackets on the same grid
# The others on the scene's grid (32^3, 642 markers); all to t = 80 / gammadot; then experiments_table.py.
#   bash verification/rbc_shear/experiments.sh [OUT]     (~15 runs, 1-3 min each on one core)
set -euo pipefail
cd "$(dirname "$0")/../.."
EXE=${CAPSFLOW:-build/apps/capsflow}
OUT=${1:-${VERIFICATION_OUT:-out/verification}/rbc_shear_exp}
PY=${PYTHON:-/usr/bin/python3}
SCENE=apps/scenes/rbc_shear.toml
T_END=${T_END:-80}
mkdir -p "$OUT"
run() {  # name mu_out rate [--set ...]
  local name=$1 mu=$2 g=$3
  shift 3
  [ -f "$OUT/$name/summary.json" ] && return
  echo "  $name: mu_out = $mu mPa s, $g 1/s"
  "$EXE" shear "$SCENE" --out "$OUT/$name" --overwrite -q --no-plot --set cell.mu_plasma_mPa_s=$mu \
    --set cell.shear_rate_per_s=$g --set time.t_end=$T_END "$@" > "$OUT/$name.log" 2>&1 || echo "  $name: FAILED (see $OUT/$name.log)"
}
for g in ${TTF_RATES:-15 30 60 120}; do run ttf_$g 28.9 $g; done
for mg in ${THRESHOLD_RUNS:-23.9:5 23.9:10 23.9:20 23.9:40 31:2 31:5 31:10 31:20 10.7:10 10.7:20 10.7:50 10.7:100}; do
  run thr${mg%%:*}_${mg##*:} ${mg%%:*} ${mg##*:}
done
fine=(--set flow.n=48 --set capsule.refine=3)  # the resolution check: 48^3 cells, 2562 markers
for g in ${FINE_RATES:-30 120}; do run ttf_${g}_fine 28.9 $g "${fine[@]}"; done
for mg in ${FINE_THRESHOLD_RUNS:-23.9:5 23.9:10 23.9:20 31:5 31:10}; do
  run thr${mg%%:*}_${mg##*:}_fine ${mg%%:*} ${mg##*:} "${fine[@]}"
done
"$PY" verification/rbc_shear/experiments_table.py "$OUT"
