#!/usr/bin/env python3
"""The cases of third_grid.sh on 64^3 / 2562, 96^3 / 10242 and 128^3 / 40962: D and theta/pi over the
last 20 %, the motion by theta (half-turns after gamma t = 20, paperlib.classify) and by the tracked
axis over [20, t_end], the half-turns over the whole run, the smallest angle, the outputs with
inverted elements, the wall time. Prints the table; writes RES/figures/third_grid.{csv,json}.

    /usr/bin/python3 verification/paper/third_grid_table.py
"""
import csv
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import paperlib as pl  # noqa: E402

CASES = [("s0.3_G0.2_L1", "Fig. 13: b/a = 0.3, λ = 1, G = 0.2"), ("s0.3_G0.05_L1", "Fig. 14: b/a = 0.3, λ = 1, G = 0.05"),
         ("s0.3_G0.1_L5", "Fig. 16: b/a = 0.3, λ = 5, G = 0.1"), ("bc_G0.2_L5", "Fig. 16: disk, λ = 5, G = 0.2")]
TAGS = ["n64r3", "n96r4", "n128r5"]


def row(case, label, tag):
    r = pl.load(case, tag)
    if r is None or not r.summary:
        return None
    s = r.t >= 0.8 * r.t_end
    with open(os.path.join(r.dir, "timeseries.csv")) as f:
        checks = [x.get("checks", "") for x in csv.DictReader(f)]
    theta = pl.classify(r)
    return {"case": case, "figure": label, "grid": tag, "t_end": r.t_end,
            "D_last20": float(np.mean(r.D[s])), "theta_over_pi_last20": float(np.mean(r.theta[s]) / np.pi),
            "half_turns": theta["flip_times"], "motion_theta": theta["motion"],
            "motion_axis": pl.classify_axis(r)["motion"],
            "lowest_min_angle_deg": float(np.nanmin(r.col("min_angle_deg"))),
            "inverted_outputs": sum("inverted_elements" in c for c in checks) if checks and "checks" in r.ts.dtype.names else None,
            "wall_s": round(r.wall, 1)}


def main():
    rows = [x for c, lab in CASES for t in TAGS if (x := row(c, lab, t))]
    print("| case | grid | D (last 20 %) | θ/π (last 20 %) | half-turns at γ̇t | motion θ / axis | smallest angle (°) | inverted outputs | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for x in rows:
        inv = "–" if x["inverted_outputs"] is None else x["inverted_outputs"]
        ht = ", ".join(f"{t:g}" for t in x["half_turns"]) or "none"
        print(f"| {x['figure']} | {x['grid']} | {x['D_last20']:.4f} | {x['theta_over_pi_last20']:+.4f} | {ht} | "
              f"{x['motion_theta']} / {x['motion_axis']} | {x['lowest_min_angle_deg']:.1f} | {inv} | {x['wall_s']:.0f} |")
    out = os.path.join(pl.RES, "figures")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "third_grid.json"), "w") as f:
        json.dump(rows, f, indent=1)
    with open(os.path.join(out, "third_grid.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows({k: (";".join(map(str, v)) if isinstance(v, list) else v) for k, v in x.items()} for x in rows)


if __name__ == "__main__":
    main()
