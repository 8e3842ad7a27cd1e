#!/usr/bin/env bash
# MPI runs against serial runs: the same summary (every final number) on 1 and 2 ranks, and a run
# stopped on 2 ranks and resumed on 1 rank / serially equal to the uninterrupted run.
#   bash verification/mpi/same_answers.sh [BUILD_DIR] [OUT_DIR]
# Writes OUT_DIR/same_answers.{csv,json} and prints the table; exit 1 if a comparison fails.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build}"
out="${2:-${VERIFICATION_OUT:-$root/out/verification}/mpi/same_answers}"
cf="$build/apps/capsflow"
mpirun_=(mpirun --allow-run-as-root --oversubscribe)
mkdir -p "$out"
S="$root/apps/scenes"
small=(--set flow.n=32 --set capsule.refine=2 --set time.t_end=2)
two=(--set flow.n=32 --set time.t_end=2)
chan=(--set flow.n=32 --set time.t_end=2)
run() {  # name, launcher (serial | npN), scene, args...
  local name=$1 how=$2 scene=$3
  shift 3
  local pre=()
  [[ $how == np* ]] && pre=("${mpirun_[@]}" -np "${how#np}")
  "${pre[@]}" "$cf" shear "$scene" "$@" --out "$out/$name" --overwrite --quiet > /dev/null
}
interrupted() {  # the same as run, stopped as by Ctrl-C after N steps: name, launcher, N, scene, args...
  local name=$1 how=$2 n=$3 scene=$4
  shift 4
  local pre=()
  [[ $how == np* ]] && pre=("${mpirun_[@]}" -np "${how#np}")
  local rc=0
  "${pre[@]}" "$cf" shear "$scene" "$@" --stop-after-steps "$n" --out "$out/$name" --overwrite --quiet > /dev/null 2>&1 || rc=$?
  [[ $rc == 2 ]] || { echo "same_answers: $name: exit $rc, expected 2 (interrupted)"; exit 1; }
}
resume() {  # name, launcher, args...
  local name=$1 how=$2
  shift 2
  local pre=()
  [[ $how == np* ]] && pre=("${mpirun_[@]}" -np "${how#np}")
  "${pre[@]}" "$cf" shear --out "$out/$name" --resume "$@" --quiet > /dev/null
}
run sphere_serial serial "$S/sphere_nh_G0.1.toml" "${small[@]}"
run sphere_serial_nowindow serial "$S/sphere_nh_G0.1.toml" "${small[@]}" --set flow.window=false
run sphere_np1 np1 "$S/sphere_nh_G0.1.toml" "${small[@]}"
run sphere_np2 np2 "$S/sphere_nh_G0.1.toml" "${small[@]}"
run sphere_np3 np3 "$S/sphere_nh_G0.1.toml" "${small[@]}"
run two_np3 np3 "$S/two_capsules_shear.toml" "${two[@]}"
run two_serial_nowindow serial "$S/two_capsules_shear.toml" "${two[@]}" --set flow.window=false
run two_np2 np2 "$S/two_capsules_shear.toml" "${two[@]}"
run channel_serial_nowindow serial "$S/channel_offcentre.toml" "${chan[@]}" --set flow.window=false
run channel_np2 np2 "$S/channel_offcentre.toml" "${chan[@]}"
# other integrators and the subdivision element (t = 1)
one=(--set flow.n=32 --set capsule.refine=2 --set time.t_end=1)
for v in rkc jfnk; do
  run ${v}_serial_nowindow serial "$S/sphere_nh_G0.1.toml" "${one[@]}" --set time.integrator=\"$v\" --set flow.window=false
  run ${v}_np2 np2 "$S/sphere_nh_G0.1.toml" "${one[@]}" --set time.integrator=\"$v\"
done
run c1_serial_nowindow serial "$S/sphere_nh_G0.1.toml" "${one[@]}" --set shell.element=\"subdivision\" --set flow.window=false
run c1_np2 np2 "$S/sphere_nh_G0.1.toml" "${one[@]}" --set shell.element=\"subdivision\"
# a viscosity contrast (Stokes flow): the Krylov solve's uniform solves on the ranks
l5=(--set flow.n=32 --set capsule.refine=2 --set time.t_end=1 --set flow.lambda=5)
run l5_serial_nowindow serial "$S/sphere_nh_G0.1.toml" "${l5[@]}" --set flow.window=false
run l5_serial serial "$S/sphere_nh_G0.1.toml" "${l5[@]}"
run l5_np2 np2 "$S/sphere_nh_G0.1.toml" "${l5[@]}"
# snapshots as HDF5 with the flow field (written by rank 0, the flow gathered from the ranks)
h5=(--set flow.n=32 --set capsule.refine=2 --set time.t_end=1 --set output.format="both" --set time.flow_every=5)
run h5_serial_nowindow serial "$S/sphere_nh_G0.1.toml" "${h5[@]}" --set flow.window=false
run h5_np2 np2 "$S/sphere_nh_G0.1.toml" "${h5[@]}"
# finite Re (the fast scheme), and its resume across rank counts (the flow's state in the checkpoint)
re=(--set flow.n=32 --set capsule.refine=2 --set time.t_end=1 --set flow.Re=0.05)
run re_serial serial "$S/sphere_nh_G0.1.toml" "${re[@]}"
run re_np2 np2 "$S/sphere_nh_G0.1.toml" "${re[@]}"
run re_restart_np2_np2 np2 "$S/sphere_nh_G0.1.toml" "${re[@]}" --stop-at 0.5
resume re_restart_np2_np2 np2
run re_restart_np2_np1 np2 "$S/sphere_nh_G0.1.toml" "${re[@]}" --stop-at 0.5
resume re_restart_np2_np1 np1
run re_restart_np2_serial np2 "$S/sphere_nh_G0.1.toml" "${re[@]}" --stop-at 0.5
resume re_restart_np2_serial serial
# interrupted after 20 steps on 2 ranks (as by Ctrl-C: no step is cut), resumed on 1 rank, on 3, serially
interrupted int_np2_np1 np2 20 "$S/sphere_nh_G0.1.toml" "${small[@]}"
resume int_np2_np1 np1
interrupted int_np2_np3 np2 20 "$S/sphere_nh_G0.1.toml" "${small[@]}"
resume int_np2_np3 np3
interrupted int_np2_serial np2 20 "$S/sphere_nh_G0.1.toml" "${small[@]}"
resume int_np2_serial serial
interrupted re_int_np2_np1 np2 10 "$S/sphere_nh_G0.1.toml" "${re[@]}"
resume re_int_np2_np1 np1
# stopped at t = 1 (the step before it is cut to end there) and resumed: on the same 2 ranks (the
# reference), on 1 rank, serially; and a serial run stopped and resumed the same way
run restart_np2_np2 np2 "$S/sphere_nh_G0.1.toml" "${small[@]}" --stop-at 1
resume restart_np2_np2 np2
run restart_serial_serial serial "$S/sphere_nh_G0.1.toml" "${small[@]}" --set flow.window=false --stop-at 1
resume restart_serial_serial serial
run restart_np2_np1 np2 "$S/sphere_nh_G0.1.toml" "${small[@]}" --stop-at 1
resume restart_np2_np1 np1
run restart_np2_serial np2 "$S/sphere_nh_G0.1.toml" "${small[@]}" --stop-at 1
resume restart_np2_serial serial
/usr/bin/python3 "$here/same_answers.py" "$out"
