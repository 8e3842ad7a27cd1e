"""The stiff scene's table (issue 13) from a folder of runs: integrator, dt, fluid solves (all of the
process, rejected and failed attempts included; those of the accepted steps; and all without the
dense-mobility assembly of the *_exact diagnostics, counted from their logs), Krylov iterations,
wall time, |D - D_ref| against the folder's `reference` run.
    python3 verification/shear/stiff_scene_table.py OUT "64^3 / 2562, G = 0.002"
-> OUT/stiff_scene.{txt,csv,json}"""
import csv
import json
import os
import re
import sys

out, label = sys.argv[1], sys.argv[2]
names = [n for n in sorted(os.listdir(out)) if os.path.exists(os.path.join(out, n, "summary.json"))]
S = {n: json.load(open(os.path.join(out, n, "summary.json"))) for n in names}
ref = S["reference"]["final"]["D_xz"]
rows = []
for n in names:
    s = S[n]
    c = s["cost"]
    model = 0
    log = os.path.join(out, n + ".log")
    if os.path.exists(log):
        model = sum(int(m) for m in re.findall(r"dense mobility assembled \((\d+) fluid solves\)", open(log).read()))
    rows.append(dict(config=n, integrator=s["integrator"], adaptive=s["adaptive"], steps=s["steps"], retries=s.get("retries", 0), mean_dt=s["mean_dt"],
                     fluid_solves=c["uniform_solves_this_process"], accepted_solves=c["fluid_solves"],
                     solves_without_model=c["uniform_solves_this_process"] - model,
                     krylov=round(c["krylov_per_step"] * s["steps"]), krylov_per_step=c["krylov_per_step"],
                     newton_per_step=c["newton_per_step"], wall_s=c["wall_seconds"], D=s["final"]["D_xz"],
                     D_error=abs(s["final"]["D_xz"] - ref), max_abs_dV=s.get("max_abs_volume_change"),
                     status=s["status"] + "".join(f" (check {f['check']} failed)" for f in s.get("checks", {}).get("failed", []))))
with open(os.path.join(out, "stiff_scene.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
json.dump(rows, open(os.path.join(out, "stiff_scene.json"), "w"), indent=2)
with open(os.path.join(out, "stiff_scene.txt"), "w") as f:
    f.write(f"stiff scene: {label}, t = 1; D_ref = {ref:.8f} (rk2, dt = 0.001)\n")
    f.write(f"{'config':30s} {'steps':>6s} {'retry':>5s} {'mean dt':>8s} {'solves':>7s} {'accept':>7s} {'w/o M':>7s} {'krylov':>7s} {'kry/st':>7s} "
            f"{'wall[s]':>8s} {'|D-Dref|':>9s} {'max|dV/V|':>9s} status\n")
    for r in rows:
        f.write(f"{r['config']:30s} {r['steps']:6d} {r['retries']:5d} {r['mean_dt']:8.4f} {r['fluid_solves']:7d} {r['accepted_solves']:7d} {r['solves_without_model']:7d} "
                f"{r['krylov']:7d} {r['krylov_per_step']:7.2f} {r['wall_s']:8.1f} {r['D_error']:9.2e} {r['max_abs_dV'] or 0:9.2e} {r['status']}\n")
print(open(os.path.join(out, "stiff_scene.txt")).read())
