#!/usr/bin/env bash
# The stiff scene of issue 13: a nearly rigid neo-Hookean sphere (G = 0.002, h = 0.02) in shear on
# 64^3 / 2562 nodes to t = 1, where the explicit step is bound by stability, not accuracy (the
# adaptive midpoint rule takes dt = 0.0062 at tolerance 1e-3 and 0.0061 at 1e-4). Explicit and
# implicit updates side by side against a reference (midpoint rule, dt = 0.001):
#   nice -n 10 bash verification/shear/run_stiff_scene.sh [OUT]
# -> OUT/<config>/summary.json and OUT/stiff_scene.{txt,csv,json} (scripts/.. relative paths).
set -euo pipefail
cd "$(dirname "$0")/../.."
EXE=${CAPSFLOW:-build/apps/capsflow}
OUT=${1:-verification/results/shear/stiff_scene}
PY=${PYTHON:-/usr/bin/python3}
mkdir -p "$OUT"
base=(apps/scenes/sphere_nh_G0.1.toml --set flow.n=64 --set capsule.refine=3 --set shell.G=0.002
      --set time.t_end=1 --set time.vtk_every=0 --set time.output_every=0.1)
run() {  # name, extra settings
  local name=$1; shift
  [ -f "$OUT/$name/summary.json" ] && { echo "  $name: done"; return; }
  echo "  $name"
  "$EXE" shear "${base[@]}" "$@" --out "$OUT/$name" -q --no-plot > "$OUT/$name.log" 2>&1 || echo "  $name: exit $?"
  rm -rf "$OUT/$name/snapshots" "$OUT/$name/checkpoint.bin" "$OUT/$name"/*.pvd "$OUT/$name"/*.png
}
run reference --set 'time.integrator="rk2"' --set time.adaptive=false --set time.dt=0.001
run rk2_adaptive_1e-3 --set 'time.integrator="rk2"' --set time.adaptive=true --set time.tolerance=1e-3
run rk2_adaptive_1e-4 --set 'time.integrator="rk2"' --set time.adaptive=true --set time.tolerance=1e-4
run rk2_dt0.006 --set 'time.integrator="rk2"' --set time.adaptive=false --set time.dt=0.006
run euler_dt0.003 --set 'time.integrator="euler"' --set time.adaptive=false --set time.dt=0.003
for dt in 0.02 0.05 0.1; do
  run jfnk_dt$dt --set 'time.integrator="jfnk"' --set time.adaptive=false --set time.dt=$dt
  run preconditioned_dt$dt --set 'time.integrator="preconditioned"' --set time.adaptive=false --set time.dt=$dt
done
run jfnk_adaptive_1e-3 --set 'time.integrator="jfnk"' --set time.adaptive=true --set time.tolerance=1e-3
"$PY" - "$OUT" <<'PYEOF'
import csv, json, os, sys
out = sys.argv[1]
names = [n for n in sorted(os.listdir(out)) if os.path.exists(os.path.join(out, n, "summary.json"))]
S = {n: json.load(open(os.path.join(out, n, "summary.json"))) for n in names}
ref = S["reference"]["final"]["D_xz"]
rows = []
for n in names:
    s = S[n]; c = s["cost"]
    rows.append(dict(config=n, integrator=s["integrator"], adaptive=s["adaptive"], steps=s["steps"], mean_dt=s["mean_dt"],
                     fluid_solves=c["fluid_solves"], krylov_per_step=c["krylov_per_step"], newton_per_step=c["newton_per_step"],
                     wall_s=c["wall_seconds"], D=s["final"]["D_xz"], D_error=abs(s["final"]["D_xz"] - ref), status=s["status"]))
with open(os.path.join(out, "stiff_scene.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0])); w.writeheader(); w.writerows(rows)
json.dump(rows, open(os.path.join(out, "stiff_scene.json"), "w"), indent=2)
with open(os.path.join(out, "stiff_scene.txt"), "w") as f:
    f.write(f"stiff scene: G = 0.002 sphere, 64^3 / 2562, t = 1; D_ref = {ref:.8f} (rk2, dt = 0.001)\n")
    f.write(f"{'config':24s} {'steps':>6s} {'mean dt':>9s} {'solves':>7s} {'krylov/st':>9s} {'wall[s]':>8s} {'|D-Dref|':>9s} status\n")
    for r in rows:
        f.write(f"{r['config']:24s} {r['steps']:6d} {r['mean_dt']:9.4f} {r['fluid_solves']:7d} {r['krylov_per_step']:9.2f} {r['wall_s']:8.1f} {r['D_error']:9.2e} {r['status']}\n")
print(open(os.path.join(out, "stiff_scene.txt")).read())
PYEOF
