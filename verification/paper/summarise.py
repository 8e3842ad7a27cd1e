#!/usr/bin/env python3
"""Every run of the paper study in one markdown table: resolution, integrator, gamma t reached,
how it ended, mesh quality (smallest element angle at the start, lowest min angle over the run and over
its first and second half, largest aspect ratio over the run), volume and area
change at the end, smallest principal tension, the run checks that fired, wall time; then the longest run of each shape.

    /usr/bin/python3 verification/paper/summarise.py [RESULTS_DIR] > verification/results/paper/runs.md
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import numpy as np  # noqa: E402
import paperlib as pl  # noqa: E402


def shape(name):
    return {"s0.9": "spheroid b/a = 0.9", "s0.5": "spheroid b/a = 0.5", "s0.3": "spheroid b/a = 0.3", "bc": "biconcave (NH)",
            "bcsk": "biconcave (Skalak)", "sph": "sphere (NH)", "sphsk": "sphere (Skalak)"}[name.split("_")[0]]


def halves(r):
    """Lowest smallest element angle over the first and the second half of the run: a mesh that
    degrades over time has a lower second number."""
    a, h = r.col("min_angle_deg"), r.t <= 0.5 * r.t_end
    return f"{np.nanmin(a[h]):.1f} / {np.nanmin(a[~h]):.1f}" if h.any() and (~h).any() else ""


def checks_fired(r):
    """The run checks that failed at some output (the time series' `checks` column): first time and
    at how many outputs."""
    out = {}
    with open(os.path.join(r.dir, "timeseries.csv")) as f:
        rd = csv.DictReader(f)
        if "checks" not in (rd.fieldnames or []):
            return "not recorded (older code)"
        n = 0
        for row in rd:
            n += 1
            c = row.get("checks", "ok")
            for k in c.split("+") if c and c != "ok" else []:
                out.setdefault(k, [row["t"], 0])[1] += 1
    return ", ".join(f"{k} (from t = {t}, at {m} of {n} outputs)" for k, (t, m) in out.items()) or "none"


def main():
    res = sys.argv[1] if len(sys.argv) > 1 else pl.RES
    d = os.path.join(res, "runs")
    runs = [pl.Run(os.path.join(d, n)) for n in sorted(os.listdir(d)) if os.path.exists(os.path.join(d, n, "timeseries.csv"))]
    print("| run | grid / nodes | integrator | γ̇t reached | status | min angle at t = 0 (°) | lowest min angle (°) | lowest min angle, 1st / 2nd half (°) | largest aspect | ΔV/V end | ΔA/A end | min tension / Gs | checks fired | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    total = 0.0
    for r in runs:
        v = pl.validity(r)
        total += v["wall_s"]
        s = r.summary or {}
        integ = s.get("integrator", "?") + (" adaptive" if s.get("adaptive") else "")
        tmin = v.get("min_principal_tension_over_Gs")
        print(f"| {r.name} | {s.get('grid', '?')}³ / {s.get('nodes', '?')} | {integ} | {v['t_reached']:.1f} | {v['status']} | "
              f"{float(r.col('min_angle_deg')[0]):.1f} | {v['lowest_min_angle_deg']:.1f} | {halves(r)} | {v['largest_aspect_ratio']:.2f} | {100 * v['final_volume_change']:+.3f} % | "
              f"{100 * v['final_area_change']:+.2f} % | {'' if tmin is None else f'{tmin:.2f}'} | {checks_fired(r)} | {v['wall_s']:.0f} |")
    print(f"\nTotal wall time of these runs: {total / 3600:.2f} h.\n")
    print("Longest run of each shape:\n")
    print("| shape | run | γ̇t | min angle at the end (°) | largest aspect at the end | ΔV/V end | status |")
    print("|---|---|---|---|---|---|---|")
    best = {}
    for r in runs:
        k = shape(r.name)
        if k not in best or r.t_end > best[k].t_end:
            best[k] = r
    for k, r in best.items():
        v = pl.validity(r)
        print(f"| {k} | {r.name} | {r.t_end:.1f} | {v['final_min_angle_deg']:.1f} | {float(r.col('max_aspect_ratio')[-1]):.2f} | "
              f"{100 * v['final_volume_change']:+.3f} % | {v['status']} |")


if __name__ == "__main__":
    main()
