#!/usr/bin/env python3
"""Plots of the inflation benchmark (paper Fig. 1): p(gamma) numerical vs exact, and error vs
run time per mesh. Usage: plot_inflation.py DIR  (reads DIR/inflation.json, writes DIR/inflation.png)"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_common import save_atomic  # noqa: E402


def main(d):
    with open(os.path.join(d, "inflation.json")) as f:
        r = json.load(f)
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.4))
    meshes = [m for m in r["meshes"] if m.get("points")]
    if meshes:
        finest = max(meshes, key=lambda m: m["elements"])
        g = [p["gamma"] for p in finest["points"]]
        ax[0].plot([1.0] + g, [0.0] + [p["p_exact"] for p in finest["points"]], "k-", lw=1.5, label="exact (70)-(71)")
    marks = "osd^v<>"
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, m in enumerate(meshes):
        c = colors[i % len(colors)]
        g = [p["gamma"] for p in m["points"]]
        ax[0].plot(g, [p["p"] for p in m["points"]], marks[i % len(marks)], mfc="none", color=c,
                   label=f'{m["elements"]} elements')
        ax[1].semilogy(g, [max(p["rel_error"], 1e-16) for p in m["points"]], marks[i % len(marks)] + "-", mfc="none", color=c,
                       label=f'{m["elements"]}: vs (70)')
        ax[1].semilogy(g, [max(p["disc_error"], 1e-16) for p in m["points"]], marks[i % len(marks)] + ":", mfc="none", color=c,
                       label=f'{m["elements"]}: discretisation')
    ax[0].set_xlabel(r"stretch $\gamma = R/\bar R$")
    ax[0].set_ylabel(r"internal pressure $p$")
    ax[0].set_title(f'inflation, {r["law"]}, h/R = {r["thickness"] / r["radius"]:g}, mode {r["mode"]}')
    ax[0].legend(fontsize=8)
    ax[1].set_xlabel(r"$\gamma$")
    ax[1].set_ylabel("relative pressure error")
    ax[1].set_title("error vs (70) (solid) and vs the thickness model (dotted)")
    ax[1].legend(fontsize=6, ncol=2)
    t = [m["seconds"] for m in meshes]
    ax[2].loglog(t, [m["max_rel_error"] for m in meshes], "o-", label="max error vs (70)")
    ax[2].loglog(t, [m["max_disc_error"] for m in meshes], "s--", label="max discretisation error")
    for m in meshes:
        ax[2].annotate(str(m["elements"]), (m["seconds"], m["max_disc_error"]), fontsize=7)
    ax[2].set_xlabel("run time per mesh [s]")
    ax[2].set_ylabel("max relative error over gamma")
    ax[2].set_title("error vs run time")
    ax[2].legend(fontsize=8)
    for a in ax:
        a.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    out = os.path.join(d, "inflation.png")
    save_atomic(fig, out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
