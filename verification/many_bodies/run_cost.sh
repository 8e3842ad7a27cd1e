#!/usr/bin/env bash
# Cost against the number of bodies: random suspensions of 1, 8, 27 and 64 neo-Hookean spheres
# (642 nodes, G = 0.1) in a 16a box on a 48^3 grid (one grid for all: what holds 64 bodies),
# `capsflow bench shear --split` at a fixed step (dt 0.02, t = 0..0.4: 20 steps of rk2) on 1 and 2
# threads, medians of 3; the peak memory of a separate run per count. Then cost_table.py.
#
#   bash verification/many_bodies/run_cost.sh     # ~5 min on 2 cores
# Runs in out/verification/many_bodies/cost/ ($VERIFICATION_OUT replaces out/verification).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
CF=${CF:-$root/build/apps/capsflow}
OUT=${VERIFICATION_OUT:-$root/out/verification}/many_bodies/cost
COUNTS=${COUNTS:-"1 8 27 64"}
mkdir -p "$OUT"
base="$root/apps/scenes/sphere_nh_G0.1.toml"
grid=(--set flow.box=16 --set flow.n=48)
fixed=(--set time.adaptive=false --set time.dt=0.02 --set time.output_every=0.2 --set time.vtk_every=0)
vb=$("$CF" mesh --shape sphere --base icosa --refine 2 --json | /usr/bin/python3 -c "import json,sys; print(json.load(sys.stdin)['volume'])")
for N in $COUNTS; do
  scene="$OUT/bodies$N.toml"
  phi=$(/usr/bin/python3 -c "print($N * $vb / 16**3)")
  "$CF" suspension "$base" --phi "$phi" --seed 3 "${grid[@]}" --out "$scene"
  [[ -f "$OUT/bench$N.json" && -z "${RERUN:-}" ]] && { echo "have $OUT/bench$N.json"; continue; }
  nice -n 10 "$CF" bench shear --scene "$scene" "${fixed[@]}" --split --threads "${THREADS_LIST:-1,2}" --repeats 3 --t-end 0.4 \
    --out "$OUT/scratch$N" --json > "$OUT/bench$N.json.tmp" && mv "$OUT/bench$N.json.tmp" "$OUT/bench$N.json"
  OMP_NUM_THREADS=1 nice -n 10 /usr/bin/time -f "%M" -o "$OUT/rss$N.txt" "$CF" shear "$scene" "${fixed[@]}" \
    --set time.t_end=0.4 --threads 1 --out "$OUT/mem$N" --overwrite --quiet --no-plot > /dev/null
done
# one body on the whole box (no window): the fluid's cost when the bodies fill the box
[[ -f "$OUT/bench1_nowindow.json" && -z "${RERUN:-}" ]] || nice -n 10 "$CF" bench shear --scene "$OUT/bodies1.toml" "${fixed[@]}" \
  --set flow.window=false --split --threads 1 --repeats 3 --t-end 0.4 --out "$OUT/scratch1" --json > "$OUT/bench1_nowindow.json"
/usr/bin/python3 "$here/cost_table.py" "$OUT" ${RESULTS:+--results}
