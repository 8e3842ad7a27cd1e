#!/usr/bin/env python3
"""The suspension runs of run_suspension.sh: the effective viscosity, N1 and N2 (time means over the
second half of each run) against the volume fraction, against the dilute limit 1 + [eta] phi of the
lone capsule on the same grid, and the smallest gap between bodies over each run. Writes
suspension.csv, suspension.json, suspension.png in the run folder and, with --results, a copy in
verification/results/many_bodies/.

    /usr/bin/python3 verification/many_bodies/suspension_table.py out/verification/many_bodies/suspension
"""
import csv, json, os, re, sys

import numpy as np

from results_io import copy_results, write_table


def late_mean(path, cols):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["t"]) for r in rows])
    late = t >= 0.5 * t[-1]
    return {c: float(np.mean([float(r[c]) for r, k in zip(rows, late) if k])) for c in cols}, float(t[-1])


def min_gap(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    g = [float(r["min_gap"]) for r in rows if "min_gap" in r and r["min_gap"] not in ("", "nan")]
    return min(g) if g else float("nan")


def main():
    out = sys.argv[1]
    single = {}
    for n in (32, 48):
        d = os.path.join(out, f"single_n{n}")
        if os.path.isfile(os.path.join(d, "summary.json")):
            m, _ = late_mean(os.path.join(d, "timeseries.csv"), ["S_xz", "S_xx", "S_yy", "S_zz"])
            single[n] = {"intrinsic_viscosity": m["S_xz"], "N1_per_phi": m["S_xx"] - m["S_zz"], "N2_per_phi": m["S_zz"] - m["S_yy"]}
    rows = []
    for d in sorted(os.listdir(out)):
        mm = re.fullmatch(r"phi([0-9.]+)_s(\d+)_n(\d+)", d)
        if not mm or not os.path.isfile(os.path.join(out, d, "summary.json")):
            continue
        phi_req, seed, n = float(mm.group(1)), int(mm.group(2)), int(mm.group(3))
        s = json.load(open(os.path.join(out, d, "summary.json")))
        m, t_end = late_mean(os.path.join(out, d, "suspension.csv"), ["volume_fraction", "effective_viscosity", "N1", "N2"])
        phi = m["volume_fraction"]
        dilute = 1 + single[n]["intrinsic_viscosity"] * phi if n in single else float("nan")
        rss = open(os.path.join(out, d + ".rss")).read().split()[-1] if os.path.isfile(os.path.join(out, d + ".rss")) else "nan"
        folded = sum(1 for b in s["bodies"] if any(f.get("check") == "inverted_elements" for f in b["checks"].get("failed", [])))
        rows.append({"phi": phi, "seed": seed, "grid": n, "bodies": len(s["bodies"]), "folded_bodies": folded, "t_end": t_end,
                     "effective_viscosity": m["effective_viscosity"], "dilute_limit": dilute,
                     "excess_over_dilute": m["effective_viscosity"] - dilute, "N1": m["N1"], "N2": m["N2"],
                     "min_gap": min_gap(os.path.join(out, d, "timeseries.csv")), "status": s["status"],
                     "wall_s": s["cost"]["wall_seconds"], "max_rss_kb": float(rss)})
    rows.sort(key=lambda r: (r["grid"], r["phi"], r["seed"]))
    print("single capsule (G = 0.1, 642 nodes), means over the second half:")
    for n, v in single.items():
        print(f"  {n}^3: [eta] = {v['intrinsic_viscosity']:.4f}, N1/phi = {v['N1_per_phi']:.4f}, N2/phi = {v['N2_per_phi']:.4f}")
    print(f"{'grid':>5} {'phi':>7} {'seed':>4} {'N':>3} {'mu_eff':>8} {'1+[eta]phi':>10} {'excess':>8} {'N1':>8} {'N2':>8} {'min gap':>8} {'folded':>6} {'wall s':>7} {'RSS MB':>7}")
    for r in rows:
        print(f"{r['grid']:>5} {r['phi']:7.4f} {r['seed']:>4} {r['bodies']:>3} {r['effective_viscosity']:8.4f} {r['dilute_limit']:10.4f} "
              f"{r['excess_over_dilute']:8.4f} {r['N1']:8.4f} {r['N2']:8.4f} {r['min_gap']:8.4f} {r['folded_bodies']:>6} {r['wall_s']:7.1f} {r['max_rss_kb'] / 1024:7.1f}")
    fit = {}
    r32 = [r for r in rows if r["grid"] == 32]
    if len(r32) >= 3:  # the excess over the dilute limit as k phi^2 (least squares), with its standard error
        p2 = np.array([r["phi"] ** 2 for r in r32])
        e = np.array([r["excess_over_dilute"] for r in r32])
        k = float(p2 @ e / (p2 @ p2))
        se = float(np.sqrt(np.sum((e - k * p2) ** 2) / (len(e) - 1) / (p2 @ p2)))
        fit = {"grid": 32, "k": k, "k_standard_error": se}
        print(f"32^3: mu_eff - (1 + [eta] phi) = k phi^2 with k = {k:.2f} +- {se:.2f} (least squares over {len(e)} runs)")
    write_table(out, "suspension", rows, {"single": {str(k): v for k, v in single.items()}, "excess_fit": fit, "runs": rows})
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    r32 = [r for r in rows if r["grid"] == 32]
    ax.plot([r["phi"] for r in r32], [r["effective_viscosity"] for r in r32], "o", label="32^3, 642 nodes")
    r48 = [r for r in rows if r["grid"] == 48]
    if r48:
        ax.plot([r["phi"] for r in r48], [r["effective_viscosity"] for r in r48], "s", label="48^3")
    p = np.linspace(0, 0.22, 50)
    for n, v in single.items():
        ax.plot(p, 1 + v["intrinsic_viscosity"] * p, "--", label=f"dilute limit, lone capsule {n}^3")
    ax.plot(p, 1 + 2.5 * p, ":", color="k", label="Einstein 1 + 2.5 phi")
    ax.set_xlabel("volume fraction"), ax.set_ylabel("effective viscosity / mu"), ax.legend(fontsize=8)
    ax.set_title("capsule suspension in shear, G = 0.1")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "suspension.png"), dpi=110)
    if "--check" in sys.argv:  # (ctest, reduced runs): completed, no contact lost, viscosity rising with phi
        r32 = [r for r in rows if r["grid"] == 32]
        mono = all(b["effective_viscosity"] > a["effective_viscosity"] for a, b in zip(r32, r32[1:]) if b["phi"] > a["phi"] + 0.01)
        ok = mono and all(r["status"] == "completed" and r["min_gap"] > 0 for r in rows) and all(r["effective_viscosity"] > 1 for r in rows)
        print("check:", "ok" if ok else "FAILED")
        if not ok:
            sys.exit(1)
    if "--results" in sys.argv:
        copy_results(out, "suspension")


if __name__ == "__main__":
    main()
