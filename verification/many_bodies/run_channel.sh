#!/usr/bin/env bash
# A capsule released off-centre in plane Poiseuille flow (apps/scenes/channel_offcentre.toml: H = 10a,
# u_max = 2.5, G = 0.1, released at z = 2) on four grids (2562 nodes) and a finer mesh to t = 300: its lateral migration,
# its speed along the channel and its shape. Then channel_table.py.
#
#   bash verification/many_bodies/run_channel.sh      # 32^3 ... 128^3 with 2562 nodes, 64^3 ... 128^3 with 10242; ~30 min
#   QUICK=1 bash verification/many_bodies/run_channel.sh   # t = 20, two grids (~1 min)
# Runs in out/verification/many_bodies/channel/ ($VERIFICATION_OUT replaces out/verification).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
CF=${CF:-$root/build/apps/capsflow}
OUT=${VERIFICATION_OUT:-$root/out/verification}/many_bodies/channel
T=${T:-300}
grids=("32 3" "48 3" "64 3" "96 3" "128 3" "64 4" "96 4" "128 4")
if [[ -n "${QUICK:-}" ]]; then T=20; grids=("32 2" "48 3"); fi
mkdir -p "$OUT"
for g in "${grids[@]}"; do
  set -- $g
  dir="$OUT/n$1_r$2_t$T"
  if [[ -f "$dir/summary.json" ]] && grep -q '"completed"' "$dir/summary.json" && [[ -z "${RERUN:-}" ]]; then echo "have $dir"; continue; fi
  echo "run $dir"
  nice -n 10 "$CF" shear "$root/apps/scenes/channel_offcentre.toml" --set flow.n="$1" --set capsule.refine="$2" \
    --set time.t_end="$T" --set time.vtk_every=0 --threads "${THREADS:-1}" --out "$dir" --overwrite --quiet --no-plot > /dev/null
done
# the time step's share: two grids again at the adaptive tolerance 1e-4 (the validation report's check)
if [[ -z "${QUICK:-}" ]]; then
  for n in 64 96; do
    dir="${OUT}_tol/n${n}_tol1e-4"
    if [[ -f "$dir/summary.json" ]] && grep -q '"completed"' "$dir/summary.json" && [[ -z "${RERUN:-}" ]]; then echo "have $dir"; continue; fi
    echo "run $dir"
    nice -n 10 "$CF" shear "$root/apps/scenes/channel_offcentre.toml" --set flow.n="$n" --set capsule.refine=3 \
      --set time.t_end="$T" --set time.vtk_every=0 --set time.tolerance=1e-4 --threads "${THREADS:-1}" --out "$dir" \
      --overwrite --quiet --no-plot > /dev/null
  done
fi
/usr/bin/python3 "$here/channel_table.py" "$OUT" "$T" ${RESULTS:+--results} ${CHECK:+--check}
