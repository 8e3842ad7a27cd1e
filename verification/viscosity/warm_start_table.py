#!/usr/bin/env python3
"""Table of run_warm_start.sh: per run the mean step, the warm start's relative residual, the Krylov
iterations and uniform solves per evaluation, and the loop's wall time.
   python3 verification/viscosity/warm_start_table.py OUT_DIR"""
import csv
import json
import sys
from pathlib import Path

out = Path(sys.argv[1])
rows = []
for label in ["fixed_dt0.04", "fixed_dt0.02", "fixed_dt0.01", "adaptive"]:
    s = json.loads((out / "runs" / label / "summary.json").read_text())
    c, v = s["cost"], s["cost"]["viscous"]
    rows.append({
        "run": label,
        "mean_dt": s["mean_dt"],
        "steps": s["steps"],
        "warm_first_residual_mean": v["warm_first_residual_mean"],
        "iterations_per_solve": v["iterations_per_solve"],
        "uniform_solves_per_evaluation": c["uniform_solves_this_process"] / v["solves"],
        "wall_seconds": c["wall_seconds"],
    })
with open(out / "warm_start.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
(out / "warm_start.json").write_text(json.dumps({"case": "G = 0.1 sphere, lambda = 5, 64^3 / 2562, t = 6", "runs": rows}, indent=1))
lines = ["| run | mean dt | steps | warm-start residual | iterations / solve | uniform solves / evaluation | wall [s] |",
         "|---|---:|---:|---:|---:|---:|---:|"]
for r in rows:
    lines.append(f"| {r['run']} | {r['mean_dt']:.4f} | {r['steps']} | {r['warm_first_residual_mean']:.2e} | "
                 f"{r['iterations_per_solve']:.2f} | {r['uniform_solves_per_evaluation']:.2f} | {r['wall_seconds']:.2f} |")
(out / "warm_start.txt").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
