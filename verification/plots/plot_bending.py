#!/usr/bin/env python3
"""Cylindrical-bending convergence of the C0 shell element. Usage: plot_bending.py DIR
(reads DIR/bending.json, writes DIR/bending.png)."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_common import save_atomic  # noqa: E402


def main(d):
    with open(os.path.join(d, "bending.json")) as f:
        r = json.load(f)
    m = r["meshes"]
    n = [x["cells"] for x in m]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    ax[0].loglog(n, [x["rel_error"] for x in m], "o-", label="|E - E_model| / E_model")
    ax[0].loglog(n, [x["membrane_fraction"] for x in m], "s--", label="membrane share of E (pollution)")
    if len(n) > 1:
        ref = m[-1]["rel_error"]
        ax[0].loglog(n, [ref * (n[-1] / k) ** 2 for k in n], "k:", label="order 2")
        ax[0].loglog(n, [m[-1]["membrane_fraction"] * (n[-1] / k) ** 4 for k in n], "k-.", label="order 4")
    ax[0].set_xlabel("cells along the strip")
    ax[0].set_ylabel("relative error")
    ax[0].set_title(f'cylindrical bending, h = {r["thickness"]}, kappa = {r["kappa"]}')
    ax[0].legend(fontsize=8)
    ax[1].loglog([x["seconds"] for x in m], [x["rel_error"] for x in m], "o-")
    for x in m:
        ax[1].annotate(str(x["cells"]), (x["seconds"], x["rel_error"]), fontsize=8)
    ax[1].set_xlabel("run time [s]")
    ax[1].set_ylabel("relative energy error")
    ax[1].set_title("error vs run time")
    for a in ax:
        a.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    out = os.path.join(d, "bending.png")
    save_atomic(fig, out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
