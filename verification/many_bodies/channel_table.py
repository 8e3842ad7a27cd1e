#!/usr/bin/env python3
"""The channel runs of run_channel.sh: the lateral position z(t) and the migration speed, the speed
along the channel against Faxen's law for a rigid sphere, the steady D, per grid; the differences
between grids. Writes channel.csv, channel.json, channel.png in the run folder and, with --results,
a copy in verification/results/many_bodies/.

    /usr/bin/python3 verification/many_bodies/channel_table.py out/verification/many_bodies/channel 100
"""
import csv, json, os, sys

import numpy as np

from results_io import copy_results, write_table

H, U_MAX, A = 10.0, 2.5, 1.0


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in ("t", "D_xz", "centroid_x", "centroid_z")}


def faxen(z):
    """Speed of a force-free rigid sphere in u = u_max (1 - (2z/H)^2), no walls: u(z) + a^2/6 lap u."""
    return U_MAX * (1 - (2 * z / H) ** 2) - A * A / 6 * 8 * U_MAX / H ** 2


def summarise(ts):
    t, x, z, D = ts["t"], ts["centroid_x"], ts["centroid_z"], ts["D_xz"]
    late = t >= 0.8 * t[-1]
    ux = np.polyfit(t[late], x[late], 1)[0]        # speed along the channel, last fifth
    uz = np.polyfit(t[late], z[late], 1)[0]        # migration speed, last fifth
    zl = z[late].mean()
    z100 = float(np.interp(100.0, t, z)) if t[-1] >= 100 else float("nan")
    return {"t_end": float(t[-1]), "z_100": z100, "z_end": float(z[-1]), "dz": float(z[-1] - z[0]), "u_x": float(ux),
            "u_z": float(uz), "z_mean_late": float(zl), "faxen_u_x": float(faxen(zl)),
            "u_x_over_faxen": float(ux / faxen(zl)), "D_end": float(D[-1])}


def main():
    out, T = sys.argv[1], sys.argv[2]
    runs = sorted(d for d in os.listdir(out) if d.endswith("_t" + T) and os.path.isfile(os.path.join(out, d, "summary.json")))
    rows, series = [], {}
    for d in runs:
        n, r = d.split("_")[0][1:], d.split("_")[1][1:]
        ts = read(os.path.join(out, d, "timeseries.csv"))
        s = summarise(ts)
        s.update({"grid": int(n), "refine": int(r), "wall_s": json.load(open(os.path.join(out, d, "summary.json")))["cost"]["wall_seconds"]})
        rows.append(s)
        series[d] = ts
    rows.sort(key=lambda s: (s["refine"], s["grid"]))
    print(f"capsule released at z = 2 in the channel H = 10, u_max = 2.5, G = 0.1 (Ca = mu u_max / Gs = 0.75), t = 0..{T}")
    print(f"{'grid':>6} {'nodes':>6} {'z(100)':>8} {'z(t_end)':>9} {'dz':>8} {'u_z':>10} {'u_x':>8} {'Faxen':>8} {'ratio':>7} {'D':>7} {'wall s':>7}")
    nodes = {2: 642, 3: 2562, 4: 10242}
    for s in rows:
        print(f"{s['grid']:>6} {nodes.get(s['refine'], 0):>6} {s['z_100']:8.4f} {s['z_end']:9.4f} {s['dz']:8.4f} {s['u_z']:10.2e} {s['u_x']:8.4f} "
              f"{s['faxen_u_x']:8.4f} {s['u_x_over_faxen']:7.4f} {s['D_end']:7.4f} {s['wall_s']:7.1f}")
    for a, b in zip(rows, rows[1:]):  # successive grids on one mesh
        if a["refine"] == b["refine"]:
            print(f"{a['grid']}^3 -> {b['grid']}^3 ({nodes.get(b['refine'], 0)} nodes): z(100) {b['z_100'] - a['z_100']:+.4f}, z(t_end) {b['z_end'] - a['z_end']:+.4f}, "
                  f"u_x {b['u_x'] - a['u_x']:+.4f}, D {b['D_end'] - a['D_end']:+.4f}")
    write_table(out, "channel", rows, {"case": "channel_offcentre", "t_end": float(T), "runs": rows})
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for d, ts in series.items():
        ax[0].plot(ts["t"], ts["centroid_z"], label=d)
        ax[1].plot(ts["t"], ts["D_xz"], label=d)
    ax[0].set_xlabel("t (1 / wall shear rate)"), ax[0].set_ylabel("z of the centroid (a)"), ax[0].legend()
    ax[1].set_xlabel("t"), ax[1].set_ylabel("D_xz")
    ax[0].set_title("lateral migration towards the centreline")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "channel.png"), dpi=110)
    if "--check" in sys.argv:  # (ctest, reduced runs): migration towards the centreline, the speed near Faxen's
        bad = [s for s in rows if not (s["dz"] < 0 and abs(s["u_x_over_faxen"] - 1) < 0.03)]
        print("check:", "ok" if not bad else f"FAILED for {bad}")
        if bad:
            sys.exit(1)
    if "--results" in sys.argv:
        copy_results(out, "channel")


if __name__ == "__main__":
    main()
