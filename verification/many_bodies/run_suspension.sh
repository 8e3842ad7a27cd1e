#!/usr/bin/env bash
# Suspensions of neo-Hookean spherical capsules (G = 0.1, 642 nodes) in simple shear at volume
# fractions 0.05 ... 0.2 (capsflow suspension, two seeds, gap 0.1), 32^3 in the 10a box, to t = 10, with the
# particle stress (time.stress); the lone capsule on the same grid for the dilute limit; phi = 0.1 on
# 48^3 for the grid's effect. Then suspension_table.py.
#
#   bash verification/many_bodies/run_suspension.sh          # ~12 min on 2 cores
#   QUICK=1 bash verification/many_bodies/run_suspension.sh  # t = 2, one seed
# Runs in out/verification/many_bodies/suspension/ ($VERIFICATION_OUT replaces out/verification).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
CF=${CF:-$root/build/apps/capsflow}
OUT=${VERIFICATION_OUT:-$root/out/verification}/many_bodies/suspension
T=${T:-10}
seeds=(1 2)
if [[ -n "${QUICK:-}" ]]; then T=2; seeds=(1); fi
base="$root/apps/scenes/sphere_nh_G0.1.toml"
common=(--set time.t_end="$T" --set time.output_every=0.1 --set time.vtk_every=0 --set time.stress=true)
mkdir -p "$OUT"
run() {  # dir scene [--set ...]
  local dir=$1 scene=$2
  shift 2
  if [[ -f "$dir/summary.json" ]] && grep -q '"completed"' "$dir/summary.json" && [[ -z "${RERUN:-}" ]]; then echo "have $dir"; return; fi
  echo "run $dir"
  nice -n 10 /usr/bin/time -f "%M" -o "$dir.rss" "$CF" shear "$scene" "$@" --threads "${THREADS:-1}" --out "$dir" --overwrite --quiet --no-plot > /dev/null
}
run "$OUT/single_n32" "$base" "${common[@]}"
run "$OUT/single_n48" "$base" "${common[@]}" --set flow.n=48
for phi in 0.05 0.1 0.15 0.2; do
  for seed in "${seeds[@]}"; do
    scene="$OUT/phi${phi}_s${seed}.toml"
    "$CF" suspension "$base" --phi "$phi" --seed "$seed" --gap 0.1 --out "$scene" > /dev/null
    run "$OUT/phi${phi}_s${seed}_n32" "$scene" "${common[@]}"
  done
done
scene="$OUT/phi0.1_s1_n48.toml"
"$CF" suspension "$base" --phi 0.1 --seed 1 --gap 0.1 --set flow.n=48 --out "$scene" > /dev/null
run "$OUT/phi0.1_s1_n48" "$scene" "${common[@]}"
/usr/bin/python3 "$here/suspension_table.py" "$OUT" ${RESULTS:+--results} ${CHECK:+--check}
