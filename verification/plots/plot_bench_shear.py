#!/usr/bin/env python3
"""Run time against accuracy of the coupled capsule run: reads the JSON of
`capsflow bench shear --json` and plots wall time against the error of the final D (against the
small-step reference on the same grid) for every configuration, marking the accuracy that counts
as "equal". Usage: plot_bench_shear.py BENCH.json [OUT.png] (default: BENCH.png)."""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_common import save_atomic  # noqa: E402


def main(path, out=None):
    with open(path) as f:
        b = json.load(f)
    pts = [(k, m) for k, m in b.get("integrators", {}).items()]
    pts += [(f'paper scheme, Re=0.01, dt={m["dt"]:g}', m) for m in b.get("paper_configuration", [])]
    pts += [(k, m) for k, m in b.get("schemes", {}).items()]
    fig, ax = plt.subplots(figsize=(9, 5.5))
    floor = 1e-7  # errors at round-off are drawn at the floor
    placed = []
    for name, m in pts:
        e = max(m["D_error"], floor)
        # move a label down when another point sits at nearly the same place
        near = sum(1 for (w, q) in placed if abs(math.log(w / m["wall_seconds"])) < 0.4 and abs(math.log(q / e)) < 0.4)
        placed.append((m["wall_seconds"], e))
        mk = "s" if "paper" in name else ("^" if "unsteady" in name else "o")
        ax.loglog(m["wall_seconds"], e, mk, ms=7)
        ax.annotate(f'{name} ({m["fluid_solves_per_step"]:.1f} solves/step)', (m["wall_seconds"], e), fontsize=7,
                    xytext=(4, 3 - 11 * near), textcoords="offset points")
    acc = b.get("accuracy", 1e-3)
    ax.axhline(acc, color="k", ls=":", label=f"equal accuracy: |D - D_ref| = {acc:g}")
    ea = b.get("equal_accuracy", {})
    title = "cost against accuracy"
    if ea.get("speedup"):
        title += f': {ea["fastest"]} is {ea["speedup"]:.1f}x faster than the paper\'s configuration'
    ax.set_title(title, fontsize=9)
    lo, hi = ax.get_xlim()
    ax.set_xlim(lo, hi * 4)  # room for the labels
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("|D(t_end) - D_ref|")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    out = out or os.path.splitext(path)[0] + ".png"
    save_atomic(fig, out)
    print(out)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None)
