#!/usr/bin/env bash
# Strong and weak scaling of MPI runs on this machine, with the split per phase, then the cost
# model fitted to them and projected to 64-4096 ranks (scaling_model.py).
#   bash verification/mpi/scaling.sh [BUILD_DIR] [OUT_DIR]       (REPEATS=3, RANKS="1 2")
# Cases (fixed steps dt = 0.002, 10 steps of rk2 = 20 fluid solves, no snapshots):
#   strong  sphere_128: one capsule (2562 nodes) in 128^3; suspension_128: 24 capsules (2562 nodes
#           each, volume fraction 0.10) in 128^3 — the same problem on 1 and 2 ranks
#   weak    128 x 128 x (64 P) cells, 12 P capsules: a fixed grid and number of bodies per rank
#   and each serially (no mpirun: the serial program with its default window solve), "ranks 0"
# Writes OUT_DIR/scaling.{csv,json}, the model's table and plot; prints the tables.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
out="${2:-${VERIFICATION_OUT:-$root/out/verification}/mpi/scaling}"
cf="$build/apps/capsflow"
repeats=${REPEATS:-3}
ranks=${RANKS:-"1 2"}
mkdir -p "$out/scenes" "$out/runs"
base="$root/apps/scenes/sphere_nh_G0.1.toml"
steps=(--set time.adaptive=false --set time.dt=0.002 --set time.t_end=0.02 --set time.output_every=0.01
       --set time.vtk_every=0 --set time.tolerance=0.001)
"$cf" suspension "$base" --phi 0.1 --seed 1 --set flow.n=128 --set capsule.refine=3 --out "$out/scenes/suspension_128.toml" > /dev/null
for P in $ranks; do  # weak: lz = 5 P, nz = 64 P, the same fraction (12 P bodies)
  "$cf" suspension "$base" --phi 0.1 --seed 1 --set flow.n=128 --set flow.lz=$((5 * P)) --set flow.nz=$((64 * P)) \
    --set capsule.refine=3 --out "$out/scenes/weak_np$P.toml" > /dev/null
done
run() {  # label, ranks (0: the serial program, its default window solve), scene, args...
  local label=$1 P=$2 scene=$3
  shift 3
  local pre=(mpirun --allow-run-as-root --oversubscribe -np "$P")
  ((P == 0)) && pre=()
  "${pre[@]}" "$cf" shear "$scene" "${steps[@]}" "$@" \
    --out "$out/runs/$label" --overwrite --quiet --no-plot > /dev/null 2> "$out/runs/$label.err" || {
    cat "$out/runs/$label.err"
    exit 1
  }
}
for r in $(seq "$repeats"); do  # interleaved: a change in the machine's load hits every variant alike
  run "sphere_128_np0_r$r" 0 "$base" --set flow.n=128 --set capsule.refine=3
  run "suspension_128_np0_r$r" 0 "$out/scenes/suspension_128.toml"
  run "weak_np0_r$r" 0 "$out/scenes/weak_np1.toml"
  for P in $ranks; do
    run "sphere_128_np${P}_r$r" "$P" "$base" --set flow.n=128 --set capsule.refine=3
    run "suspension_128_np${P}_r$r" "$P" "$out/scenes/suspension_128.toml"
    run "weak_np${P}_r$r" "$P" "$out/scenes/weak_np$P.toml"
  done
done
/usr/bin/python3 "$here/scaling_table.py" "$out"
/usr/bin/python3 "$here/scaling_model.py" "$out"
