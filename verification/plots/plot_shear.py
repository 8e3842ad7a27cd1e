#!/usr/bin/env python3
"""Plots of a capsule run: D_xz and theta against time, volume/area change, cost per step, with the
published steady values of verification/reference/ drawn where they apply (neo-Hookean sphere,
lambda = 1). Usage: plot_shear.py RUN_DIR  (reads timeseries.csv, summary.json; writes shear.png)"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_common import save_atomic  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REF = os.path.join(HERE, "..", "reference", "sphere_nh_lambda1.csv")


def reference_for(G):
    """Published steady D at this G (neo-Hookean sphere, lambda = 1), or {}."""
    if not os.path.exists(REF):
        return {}
    with open(REF) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    head, data = rows[0], rows[1:]
    for r in data:
        if abs(float(r[0]) - G) < 1e-9:
            return {head[i]: float(v) for i, v in enumerate(r) if i > 0 and v != ""}
    return {}


def main(d):
    with open(os.path.join(d, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    t = [float(r["t"]) for r in rows]
    col = lambda k: [float(r[k]) for r in rows]  # noqa: E731
    fig, ax = plt.subplots(2, 2, figsize=(11, 7.5))
    label = f'{s["shape"]}, {s["law"]}, G = {s["G"]:g} (= Ca of Pozrikidis), $\\lambda$ = {s["lambda"]:g}, grid {s["grid"]}$^3$, {s["nodes"]} nodes'
    ax[0, 0].plot(t, col("D_xz"), "b-", label="capsflow")
    # theta of the initial sphere is undefined: drawn from the first deformed output on
    th = [(ti, v / math.pi) for ti, v, D in zip(t, col("theta"), col("D_xz")) if D > 1e-9]
    ax[0, 1].plot([p[0] for p in th], [p[1] for p in th], "b-", label="capsflow")
    if s["shape"] == "sphere" and s["law"] == "neo-hookean" and abs(s["lambda"] - 1) < 1e-12:
        ref = reference_for(s["G"])
        styles = {"D_RP1998": ("r--", "Ramanujan & Pozrikidis 1998"), "D_DB2008": ("g-.", "Doddi & Bagchi 2008")}
        for k, (st, name) in styles.items():
            if k in ref:
                ax[0, 0].axhline(ref[k], color=st[0], ls=st[1:], label=name)
        ax[0, 0].axhline(25 * s["G"] / 4, color="k", ls=":", label="small deformation 25G/4")
        ax[0, 1].axhline(0.25, color="k", ls=":", label=r"$\theta \to \pi/4$ (G $\to$ 0)")
    ax[0, 0].set_ylabel(r"$D_{xz}$")
    ax[0, 1].set_ylabel(r"$\theta / \pi$")
    ax[1, 0].plot(t, [100 * v for v in col("volume_change")], label="volume")
    ax[1, 0].plot(t, [100 * v for v in col("area_change")], label="area")
    ax[1, 0].set_ylabel("change [%]")
    ax[1, 1].plot(t[1:], col("fluid_solves")[1:], ".", ms=3, label="fluid solves / step")
    if max(col("newton")) > 0:
        ax[1, 1].plot(t[1:], col("newton")[1:], ".", ms=3, label="Newton iterations / step")
    ax[1, 1].set_ylabel("per step")
    ax[1, 1].set_ylim(bottom=0)
    dt_ax = ax[1, 1].twinx()  # the step size (adaptive runs change it)
    dt_ax.plot(t[1:], col("dt")[1:], "k-", lw=0.8, label="dt (right axis)")
    dt_ax.set_ylabel("dt")
    dt_ax.set_ylim(bottom=0)
    dt_ax.legend(fontsize=7, loc="lower right")
    for a in ax.flat:
        a.set_xlabel(r"$\dot\gamma t$")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle(label, fontsize=9)
    fig.tight_layout()
    out = os.path.join(d, "shear.png")
    save_atomic(fig, out)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
