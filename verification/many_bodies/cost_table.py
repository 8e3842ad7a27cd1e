#!/usr/bin/env python3
"""run_cost.sh's bench runs: the time per step and its split (fluid, spread_interp, shell, contact,
diagnostics, io, other) against the number of bodies on 1 and 2 threads, the peak memory, and the
growth of each part against the total nodes (the fluid's should not grow). Writes cost.csv,
cost.json, cost.png in the run folder and, with --results, a copy in verification/results/many_bodies/.

    /usr/bin/python3 verification/many_bodies/cost_table.py out/verification/many_bodies/cost
"""
import csv, json, os, re, sys

from results_io import copy_results, write_table

PARTS = ["fluid", "spread_interp", "shell", "contact", "diagnostics", "io", "other"]


def main():
    out = sys.argv[1]
    rows = []
    for f in sorted(os.listdir(out), key=lambda s: int(re.sub(r"\D", "", s) or 0)):
        m = re.fullmatch(r"bench(\d+)\.json", f)
        if not m:
            continue
        n = int(m.group(1))
        j = json.load(open(os.path.join(out, f)))
        rss = os.path.join(out, f"rss{n}.txt")
        mem = float(open(rss).read().split()[-1]) / 1024 if os.path.isfile(rss) else float("nan")
        for r in j["split"]:
            steps = r["steps"]
            row = {"bodies": n, "nodes": 642 * n, "threads": r["threads"], "steps": steps,
                   "ms_per_step": 1e3 * r["wall_s"] / steps, "peak_rss_MB": mem}
            for p in PARTS:
                row[p + "_ms_per_step"] = 1e3 * r[p + "_s"] / steps
            rows.append(row)
    print("time per step [ms] (medians of 3; 48^3 grid, 16a box, 642 nodes per body, rk2 at dt 0.02: 2 fluid solves per step)")
    print(f"{'bodies':>6} {'thr':>3} {'total':>8} " + " ".join(f"{p:>13}" for p in PARTS) + f" {'RSS MB':>7}")
    for r in rows:
        print(f"{r['bodies']:>6} {r['threads']:>3} {r['ms_per_step']:8.2f} " + " ".join(f"{r[p + '_ms_per_step']:13.2f}" for p in PARTS)
              + f" {r['peak_rss_MB']:7.1f}")
    nw = os.path.join(out, "bench1_nowindow.json")
    if os.path.isfile(nw):
        r = json.load(open(nw))["split"][0]
        print(f"1 body without the window (the whole box): fluid {1e3 * r['fluid_s'] / r['steps']:.2f} ms per step")
    for thr in sorted({r["threads"] for r in rows}):
        rs = [r for r in rows if r["threads"] == thr]
        a, b = rs[0], rs[-1]
        k = b["nodes"] / a["nodes"]
        print(f"{thr} thread(s): from {a['bodies']} to {b['bodies']} bodies (x{k:.0f} nodes): total x{b['ms_per_step'] / a['ms_per_step']:.1f}, "
              + ", ".join(f"{p} x{b[p + '_ms_per_step'] / max(a[p + '_ms_per_step'], 1e-9):.1f}" for p in PARTS))
    write_table(out, "cost", rows, {"grid": [48, 48, 48], "box": 16, "runs": rows})
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, thr in zip(axs, sorted({r["threads"] for r in rows})):
        rs = [r for r in rows if r["threads"] == thr]
        x = [r["bodies"] for r in rs]
        ax.loglog(x, [r["ms_per_step"] for r in rs], "k-o", label="total")
        for p in PARTS:
            ax.loglog(x, [max(r[p + "_ms_per_step"], 1e-3) for r in rs], "-.", label=p)
        ax.loglog(x, [rs[0]["ms_per_step"] * v / x[0] for v in x], ":", color="gray", label="linear in bodies")
        ax.set_xlabel("bodies"), ax.set_title(f"{thr} thread(s)")
    axs[0].set_ylabel("ms per step"), axs[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cost.png"), dpi=110)
    if "--results" in sys.argv:
        copy_results(out, "cost")


if __name__ == "__main__":
    main()
