#!/usr/bin/env python3
"""Error table, mesh convergence and plot of the red-cell stretching test (run.sh): the axial and
transverse diameters of each run against the experimental means of Mills et al. (2004)
(verification/reference/mills2004_rbc_stretch_experiment.csv), the model interpolated linearly
between its load steps at the experimental forces; the runs' differences at 50, 100, 150, 200 pN;
the HemoCell reference curve drawn for orientation. Writes rbc_stretch_table.{csv,json,txt} and
rbc_stretch.png into the run folder.

    /usr/bin/python3 verification/rbc_stretch/table.py out/verification/rbc_stretch
"""
import csv
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
REF = os.path.join(HERE, "..", "reference")
RUNS = ["refine2", "refine3", "refine4", "refine5", "refine3_C1000", "refine2_p2", "refine3_p2"]
MARKS = [50.0, 100.0, 150.0, 200.0]


def read_csv(path):
    return list(csv.DictReader(line for line in open(path) if not line.startswith("#")))


def experiment():
    rows = read_csv(os.path.join(REF, "mills2004_rbc_stretch_experiment.csv"))
    out = {}
    for q in ("axial", "transverse"):
        mean = sorted((float(r["force_pN"]), float(r["diameter_um"])) for r in rows if r["quantity"] == q and r["kind"] == "mean")
        bars = {k: sorted((float(r["force_pN"]), float(r["diameter_um"])) for r in rows if r["quantity"] == q and r["kind"] == k)
                for k in ("lower", "upper")}
        out[q] = dict(mean=mean, **bars)
    return out


def load_runs(folder):
    runs = {}
    for name in RUNS:
        p = os.path.join(folder, name, "stretch.json")
        if os.path.exists(p):
            runs[name] = json.load(open(p))
    return runs


def compare(run, exp):
    F = np.array(run["forces_pN"])
    rows = []
    for q, key in (("axial", "axial_um"), ("transverse", "transverse_um")):
        D = np.array(run[key])
        for f, d in exp[q]["mean"]:
            if f < 0 or f > F[-1]:
                continue
            m = float(np.interp(f, F, D))
            lo = min(exp[q]["lower"], key=lambda b: abs(b[0] - f))[1]  # the bar ends at the nearest force
            hi = min(exp[q]["upper"], key=lambda b: abs(b[0] - f))[1]
            rows.append(dict(quantity=q, force_pN=f, experiment_um=d, model_um=m, diff_um=m - d, diff_pct=100 * (m - d) / d,
                             bar_lower_um=lo, bar_upper_um=hi, within_bar=bool(lo <= m <= hi)))
    return rows


def at_marks(run):
    F = np.array(run["forces_pN"])
    return {q: [float(np.interp(f, F, run[k])) if f <= F[-1] else None for f in [0.0] + MARKS]
            for q, k in (("axial", "axial_um"), ("transverse", "transverse_um"))}


def plot(runs, exp, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    for q, c in (("axial", "C0"), ("transverse", "C3")):
        f, d = zip(*exp[q]["mean"])
        ax.plot(f, d, "o", color=c, label=f"Mills et al. 2004, {q} (mean and bar ends)")
        for k in ("lower", "upper"):
            ax.plot(*zip(*exp[q][k]), "_", color=c, ms=10)
    ref = read_csv(os.path.join(REF, "hemocell_rbc_stretch_reference_curve.csv"))
    for q in ("axial", "transverse"):
        pts = [(float(r["force_pN"]), float(r["diameter_um"])) for r in ref if r["quantity"] == q]
        ax.plot(*zip(*pts), ":", color="gray", label="HemoCell reference curve" if q == "axial" else None)
    styles = {"refine2": "-.", "refine3": "--", "refine4": "-", "refine5": "-", "refine3_C1000": (0, (1, 1)),
              "refine2_p2": (0, (3, 1, 1, 1)), "refine3_p2": (0, (3, 1, 1, 1))}
    for name, run in runs.items():
        p = run["parameters"]
        lab = f"capsflow {p['element']} {p['nodes']} nodes, C = {p['C']:g}"
        c = "C2" if p["element"] == "p2" else "k"
        ax.plot(run["forces_pN"], run["axial_um"], linestyle=styles.get(name, "-"), color=c, label=lab)
        ax.plot(run["forces_pN"], run["transverse_um"], linestyle=styles.get(name, "-"), color=c)
    ax.set_xlabel("force on each bead [pN]"); ax.set_ylabel("diameter [um]")
    ax.set_title("red cell in optical tweezers: axial (up) and transverse (down) diameter")
    ax.legend(fontsize=7); ax.grid(alpha=0.3)
    fig.tight_layout(); fig.savefig(path, dpi=120)


def main():
    folder = sys.argv[1]
    exp, runs = experiment(), load_runs(folder)
    if not runs:
        sys.exit(f"no runs under {folder}")
    table = {name: compare(run, exp) for name, run in runs.items()}
    summary = {"runs": {}, "experiment": "Mills et al. 2004 (digitised in UvaCsl/HemoCell)"}
    lines = []
    for name, run in runs.items():
        p, rows = run["parameters"], table[name]
        worst = {q: max((r for r in rows if r["quantity"] == q), key=lambda r: abs(r["diff_um"]), default=None)
                 for q in ("axial", "transverse")}
        summary["runs"][name] = dict(nodes=p["nodes"], elements=p["elements"], element=p["element"], C=p["C"],
                                     wall_seconds=run["wall_seconds"], converged=run["converged"],
                                     diameters_at=dict(forces_pN=[0.0] + MARKS, **at_marks(run)),
                                     worst=worst, rows=rows)
        lines.append(f"{name}: {p['element']}, {p['elements']} elements, {p['nodes']} nodes, C = {p['C']:g}, "
                     f"wall {run['wall_seconds']:.1f} s, converged {run['converged']}, last load {run['forces_pN'][-1]:.1f} pN")
        lines.append(f"  {'quantity':10s} {'F [pN]':>7s} {'exp [um]':>9s} {'bar [um]':>13s} {'model [um]':>10s} {'diff [um]':>9s} "
                     f"{'diff [%]':>8s}  in bar")
        for r in rows:
            lines.append(f"  {r['quantity']:10s} {r['force_pN']:7.1f} {r['experiment_um']:9.3f} {r['bar_lower_um']:6.2f}-{r['bar_upper_um']:<6.2f} "
                         f"{r['model_um']:10.3f} {r['diff_um']:9.3f} {r['diff_pct']:8.1f}  {'yes' if r['within_bar'] else 'no'}")
        iters = [i for i in run["newton_iterations"][1:]]
        lines.append(f"  Newton iterations per load step: at most {max(iters) if iters else 0}; thickness (z extent) "
                     f"{min(run['thickness_um']):.2f}-{max(run['thickness_um']):.2f} um")
    lines.append("diameters [um] at 0, 50, 100, 150, 200 pN (axial / transverse)")
    for name, s in summary["runs"].items():
        d = s["diameters_at"]
        lines.append(f"  {name:20s} " + "  ".join(f"{a:.3f}/{t:.3f}" for a, t in zip(d["axial"], d["transverse"]) if a is not None))
    p2 = [n for n in ("refine2", "refine3", "refine4", "refine5") if n in runs]
    if len(p2) >= 2:
        lines.append("mesh convergence: change of the diameters from one mesh to the next [um]")
        conv = {}
        for a, b in zip(p2, p2[1:]):
            da, db = summary["runs"][a]["diameters_at"], summary["runs"][b]["diameters_at"]
            conv[f"{a}->{b}"] = {q: [None if x is None or y is None else y - x for x, y in zip(da[q], db[q])][1:] for q in ("axial", "transverse")}
            lines.append(f"  {a}->{b}: axial " + " ".join(f"{v:+.4f}" for v in conv[f'{a}->{b}']["axial"] if v is not None)
                         + "  transverse " + " ".join(f"{v:+.4f}" for v in conv[f'{a}->{b}']["transverse"] if v is not None))
        summary["mesh_convergence"] = conv
    text = "\n".join(lines)
    print(text)
    open(os.path.join(folder, "rbc_stretch_table.txt"), "w").write(text + "\n")
    json.dump(summary, open(os.path.join(folder, "rbc_stretch_table.json"), "w"), indent=1)
    with open(os.path.join(folder, "rbc_stretch_table.csv"), "w") as f:
        f.write("run,quantity,force_pN,experiment_um,bar_lower_um,bar_upper_um,model_um,diff_um,diff_pct,within_bar\n")
        for name, rows in table.items():
            for r in rows:
                f.write(f"{name},{r['quantity']},{r['force_pN']:.6g},{r['experiment_um']:.6g},{r['bar_lower_um']:.6g},"
                        f"{r['bar_upper_um']:.6g},{r['model_um']:.6g},{r['diff_um']:.6g},{r['diff_pct']:.4g},{int(r['within_bar'])}\n")
    plot(runs, exp, os.path.join(folder, "rbc_stretch.png"))


if __name__ == "__main__":
    main()
