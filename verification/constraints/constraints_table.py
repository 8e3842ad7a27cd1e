#!/usr/bin/env python3
"""Table and plot of run_constraints.sh: per run the modulus, the largest |A/A0 - 1| and |V/V0 - 1|
over the run (time series area_change, volume_change), the final D, the steps and the loop's wall.
   python3 verification/constraints/constraints_table.py OUT_DIR"""
import csv
import json
import sys
from pathlib import Path

out = Path(sys.argv[1])
rows = []
for d in sorted((out / "runs").iterdir()):
    s = json.loads((d / "summary.json").read_text())
    ts = list(csv.DictReader(open(d / "timeseries.csv")))
    kind, k = d.name.rsplit("_k", 1)
    rows.append({
        "run": d.name, "constraint": "area" if kind == "area" else "volume", "k": float(k),
        "kernel": "roma3" if "roma3" in kind else "divfree",
        "max_abs_area_change": max(abs(float(r["area_change"])) for r in ts),
        "max_abs_volume_change": max(abs(float(r["volume_change"])) for r in ts),
        "D_final": s["final"]["D_xz"], "steps": s["steps"], "wall_seconds": s["cost"]["wall_seconds"],
    })
rows.sort(key=lambda r: (r["constraint"], r["k"]))
with open(out / "constraints.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
(out / "constraints.json").write_text(json.dumps({"case": "G = 0.1 sphere, 32^3 / 642, t = 10", "runs": rows}, indent=1))
lines = ["| constraint | k | kernel | max abs(A/A0 - 1) | max abs(V/V0 - 1) | D at t = 10 | steps | wall [s] |",
         "|---|---:|---|---:|---:|---:|---:|---:|"]
for r in rows:
    lines.append(f"| {r['constraint']} | {r['k']:g} | {r['kernel']} | {r['max_abs_area_change']:.2e} | "
                 f"{r['max_abs_volume_change']:.2e} | {r['D_final']:.4f} | {r['steps']} | {r['wall_seconds']:.2f} |")
(out / "constraints.txt").write_text("\n".join(lines) + "\n")
print("\n".join(lines))

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
fig, ax = plt.subplots(1, 2, figsize=(10, 3.6))
for d in sorted((out / "runs").iterdir()):
    ts = list(csv.DictReader(open(d / "timeseries.csv")))
    t = [float(r["t"]) for r in ts]
    if d.name.startswith("area"):
        ax[0].plot(t, [float(r["area_change"]) for r in ts], label=d.name)
    else:
        ax[1].plot(t, [float(r["volume_change"]) for r in ts], label=d.name)
ax[0].set(xlabel="shear time", ylabel="A/A0 - 1", title="global area constraint")
ax[1].set(xlabel="shear time", ylabel="V/V0 - 1", title="global volume constraint (3-point kernel)")
for a in ax:
    a.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out / "constraints.png", dpi=120)
print("wrote", out / "constraints.png")
