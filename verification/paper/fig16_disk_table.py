"""Table of fig16_disk.sh: each disk run classified by the theta criterion (paperlib.classify: a
downward crossing of -pi/2 after t = 20), by the tracked principal axis (paperlib.classify_axis over
[20, t_end]: the span and net turn of the axis angle) and by the material measure (the marker node's
turn relative to the axis), with the theta jumps (the largest change of theta between two outputs,
and where), the smallest axis gap and D at those jumps, and the mesh's state (lowest smallest angle,
inverted elements and mesh-scale tension noise reported by the run checks). Writes RES/figures/fig16_disk_<tag>.{txt,csv,json}.

    /usr/bin/python3 verification/paper/fig16_disk_table.py n64r3
"""
import csv
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import paperlib as pl  # noqa: E402


def jumps(run, t1=pl.T_TRANSIENT, n=3):
    """The n largest changes of theta between consecutive outputs after t1: (t, dtheta/pi, D, axis_gap)."""
    t, th, D, gap = run.t, run.theta, run.D, run.col("axis_gap")
    d = np.abs(np.diff(th))
    order = [i for i in np.argsort(d)[::-1] if t[i + 1] > t1][:n]
    return [(float(t[i + 1]), float(d[i] / math.pi), float(D[i + 1]), float(gap[i + 1])) for i in order]


def window_turns(run, t1, t2):
    """Over [t1, t2]: the tracked axis's net turn and the marker node's turn relative to it (units of
    pi; clockwise positive for the axis, as classify_axis), and the smallest axis gap."""
    t, a, al, g = run.t, run.col("axis_angle"), run.col("alpha"), run.col("axis_gap")
    s = (t >= t1) & (t <= t2) & np.isfinite(a)
    return {"axis_turn_over_pi": float(a[s][0] - a[s][-1]) / math.pi,
            "material_turn_over_pi": float((al[s][-1] - a[s][-1]) - (al[s][0] - a[s][0])) / math.pi,
            "min_axis_gap": float(np.nanmin(g[s]))}


def row(name, tag):
    run = pl.load(name, tag)
    if run is None:
        return None
    th = pl.classify(run)
    ax = pl.classify_axis(run)
    with open(os.path.join(run.dir, "timeseries.csv")) as f:  # (text: numpy reads the column as NaN)
        checks = [(float(r["t"]), r["checks"]) for r in csv.DictReader(f)]
    inverted = [t for t, c in checks if "inverted_elements" in c]
    noise = [t for t, c in checks if "tension_noise" in c]
    v = pl.validity(run)
    return {
        "run": run.name, "t_end": run.t_end,
        "theta_motion": th["motion"], "theta_flips_after_20": th["flips_after_transient"],
        "theta_flip_times": th["flip_times"],
        "axis_motion": ax.get("motion"), "axis_span_over_pi": ax.get("axis_span_over_pi"),
        "axis_turn_over_pi": ax.get("axis_turn_over_pi"), "material_turn_over_pi": ax.get("material_turn_over_pi"),
        "min_axis_gap": ax.get("min_axis_gap"),
        "largest_theta_jumps": jumps(run),
        "transient_0_20": window_turns(run, 0.0, pl.T_TRANSIENT),
        "D_end": float(run.D[-1]), "lowest_min_angle_deg": v["lowest_min_angle_deg"],
        "outputs_with_inverted_elements": len(inverted), "first_inverted_t": min(inverted) if inverted else None,
        "outputs_with_tension_noise": len(noise), "first_tension_noise_t": min(noise) if noise else None,
        "wall_s": v["wall_s"],
    }


def main():
    tag = sys.argv[1] if len(sys.argv) > 1 else pl.TAG
    rows = [r for r in (row(f"bc_G{G}_L5_dt05", tag) for G in ("0.2", "0.1")) if r]
    lines = []
    for r in rows:
        lines.append(f"{r['run']}: t = {r['t_end']:g}, wall {r['wall_s']} s")
        lines.append(f"  theta criterion: {r['theta_motion']} ({r['theta_flips_after_20']} flips after t = 20; "
                     f"all flips at t = {r['theta_flip_times']})")
        lines.append(f"  axis over [20, {r['t_end']:g}]: {r['axis_motion']}, span {r['axis_span_over_pi']:.3f} pi, "
                     f"net turn {r['axis_turn_over_pi']:+.3f} pi, smallest axis gap {r['min_axis_gap']:.2e}")
        lines.append(f"  material turn relative to the axis: {r['material_turn_over_pi']:+.2f} pi")
        w = r["transient_0_20"]
        lines.append(f"  transient [0, 20]: axis turn {w['axis_turn_over_pi']:+.3f} pi, material turn relative to it "
                     f"{w['material_turn_over_pi']:+.3f} pi, smallest axis gap {w['min_axis_gap']:.2e}")
        lines.append("  largest theta jumps after t = 20 (t, |dtheta|/pi, D, axis gap): "
                     + "; ".join(f"({a:.2f}, {b:.3f}, {c:.2e}, {d:.1e})" for a, b, c, d in r["largest_theta_jumps"]))
        lines.append(f"  D at the end {r['D_end']:.4f}; lowest smallest angle {r['lowest_min_angle_deg']:.1f} deg; "
                     f"outputs with inverted elements: {r['outputs_with_inverted_elements']} (from t = {r['first_inverted_t']}); "
                     f"with tension noise: {r['outputs_with_tension_noise']} (from t = {r['first_tension_noise_t']})")
    text = "\n".join(lines)
    print(text)
    out = os.path.join(pl.RES, "figures", f"fig16_disk_{tag}")
    with open(out + ".txt", "w") as f:
        f.write(text + "\n")
    with open(out + ".json", "w") as f:
        json.dump(rows, f, indent=2)
    with open(out + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=[k for k in rows[0] if k not in ("theta_flip_times", "largest_theta_jumps",
                                                                         "transient_0_20")],
                           extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
