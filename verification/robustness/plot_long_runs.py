#!/usr/bin/env python3
"""Table and plot of the long runs (long_runs.sh): status, the checks that failed (first time,
worst value), steadiness, final D and volume change; D and |dV/V| against time with the first
failure of each check marked. Usage: plot_long_runs.py RESULTS_DIR"""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "plots"))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_common import save_atomic  # noqa: E402


def main(res):
    names = sorted(d for d in os.listdir(res) if os.path.exists(os.path.join(res, d, "summary.json")))
    table = []
    fig, ax = plt.subplots(2, max(1, len(names)), figsize=(6 * max(1, len(names)), 7), squeeze=False)
    for j, n in enumerate(names):
        with open(os.path.join(res, n, "summary.json")) as f:
            s = json.load(f)
        with open(os.path.join(res, n, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
        st = s["steady"]
        fails = s["checks"]["failed"]
        table.append({"run": n, "status": s["status"], "t": s["t"], "steps": s["steps"],
                      "wall_s": round(s["cost"]["wall_seconds"], 1), "final_D": s["final"]["D_xz"],
                      "final_dV": s["final"]["volume_change"], "min_angle": s["final"]["min_angle_deg"],
                      "steady": st["steady"], "D_range": st["D_xz_range"],
                      "checks_failed": "; ".join(f"{f['check']} from t = {f['first_t']:g} (worst {f['worst_value']:.4g} at "
                                                 f"t = {f['worst_t']:g}, threshold {f['threshold']:g})" for f in fails) or "none"})
        t = [float(r["t"]) for r in rows]
        ax[0, j].plot(t, [float(r["D_xz"]) for r in rows], "b-", lw=0.8)
        ax[1, j].plot(t, [100 * abs(float(r["volume_change"])) for r in rows], "k-", lw=0.8, label="|dV/V| [%]")
        ax[1, j].axhline(100 * s["checks"]["thresholds"]["volume_change"], color="r", ls=":", label="checks.volume_change")
        for f in fails:
            for a in ax[:, j]:
                a.axvline(f["first_t"], color="r", lw=0.6, alpha=0.6)
            ax[0, j].annotate(f["check"], (f["first_t"], ax[0, j].get_ylim()[0]), fontsize=7, rotation=90, color="r")
        ax[0, j].set_title(f"{n}: {s['status']}, {'steady' if st['steady'] else 'not steady'}", fontsize=9)
        ax[0, j].set_ylabel(r"$D_{xz}$")
        ax[1, j].set_ylabel("|dV/V| [%]")
        ax[1, j].legend(fontsize=7)
        for a in ax[:, j]:
            a.set_xlabel(r"$\dot\gamma t$")
            a.grid(True, alpha=0.3)
    fig.tight_layout()
    save_atomic(fig, os.path.join(res, "long_runs.png"))
    with open(os.path.join(res, "long_runs.json"), "w") as f:
        json.dump(table, f, indent=1)
    with open(os.path.join(res, "long_runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    for r in table:
        print(r)


if __name__ == "__main__":
    main(sys.argv[1])
