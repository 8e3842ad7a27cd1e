"""Table of folds_bending.sh: per run the outputs with inverted elements, the smallest angle, D and
theta/pi over the last 20 %, the motion by theta and by the tracked axis, and the wall time. Prints
it; writes RES/figures/folds_bending.{csv,json}.

    /usr/bin/python3 verification/paper/folds_table.py
"""
import csv
import glob
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import paperlib as pl  # noqa: E402

RES = pl.RES


def row(d):
    r = pl.Run(d)
    if not r.summary:
        return None
    with open(os.path.join(d, "timeseries.csv")) as f:
        inv = [float(x["t"]) for x in csv.DictReader(f) if "inverted_elements" in x["checks"]]
    s = r.t >= 0.8 * r.t_end
    name = os.path.basename(d)
    return {"run": name, "element": "subdivision" if "_sub" in name else "p2",
            "bending_modulus": float(name.split("Kb")[1].split("_")[0]) if "Kb" in name else 0.0,
            "t_end": r.t_end, "inverted_outputs": len(inv), "first_inverted_t": inv[0] if inv else None,
            "lowest_min_angle_deg": float(np.nanmin(r.col("min_angle_deg"))),
            "D_last20": float(np.mean(r.D[s])), "theta_over_pi_last20": float(np.mean(r.theta[s]) / np.pi),
            "motion_theta": pl.classify(r)["motion"], "motion_axis": pl.classify_axis(r)["motion"],
            "wall_s": round(r.wall, 1)}


def main():
    rows = []
    for lam in ("1", "5"):
        for d in sorted(glob.glob(os.path.join(RES, "runs", f"s0.3_G0.2_L{lam}*_n96r4"))):
            x = row(d)
            if x:
                x["lambda"] = float(lam)
                rows.append(x)
    print("| run | inverted outputs (first at) | smallest angle (°) | D | θ/π | motion θ / axis | wall (s) |")
    print("|---|---|---|---|---|---|---|")
    for x in rows:
        first = f" (from {x['first_inverted_t']:g})" if x["first_inverted_t"] is not None else ""
        print(f"| {x['run']} | {x['inverted_outputs']}{first} | {x['lowest_min_angle_deg']:.1f} | {x['D_last20']:.4f} | "
              f"{x['theta_over_pi_last20']:+.4f} | {x['motion_theta']} / {x['motion_axis']} | {x['wall_s']:.0f} |")
    out = os.path.join(RES, "figures")
    if rows:
        with open(os.path.join(out, "folds_bending.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        json.dump(rows, open(os.path.join(out, "folds_bending.json"), "w"), indent=1)


if __name__ == "__main__":
    main()
