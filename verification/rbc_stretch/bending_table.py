#!/usr/bin/env python3
"""The red-cell stretching test with the two bending models side by side (run.sh): bending from the
shell's thickness (refineK: a 0.41 um thick shell, S11) against the direct Kirchhoff-Love bending
energy of modulus kappa on a pure membrane (refineK_direct, nu_b = 1/2; refine3_direct_nu1: nu_b = 1),
and the membrane without bending (refine3_membrane). Prints and writes into the run folder
rbc_stretch_bending.{txt,csv,json,png} and rbc_stretch_bending_diameters.csv: the diameters at 0, 50, ..., 200 pN, wall times and Newton
iterations of every run; the direct runs' mesh convergence; the direct minus the thickness result on
each mesh; the finest meshes of both against Mills et al. (2004) at the experimental forces (the
model interpolated linearly between its load steps, as in table.py).

    /usr/bin/python3 verification/rbc_stretch/bending_table.py out/verification/rbc_stretch
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from table import MARKS, at_marks, compare, experiment  # noqa: E402

REFINES = [2, 3, 4, 5]
EXTRA = ["refine3_direct_nu1", "refine4_direct_nu1", "refine3_direct_k5e-20", "refine3_direct_k8e-19", "refine3_membrane"]


def load(folder):
    runs = {}
    for name in [f"refine{r}{s}" for r in REFINES for s in ("", "_direct")] + EXTRA:
        p = os.path.join(folder, name, "stretch.json")
        if os.path.exists(p):
            runs[name] = json.load(open(p))
    return runs


def label(run):
    p = run["parameters"]
    b = p.get("bending", "none" if p["membrane"] else "thickness")
    if b == "direct":
        k = "" if p["kappa_J"] == 2e-19 else f", kappa = {p['kappa_J']:g} J"
        return f"direct (nu_b = {p['bending_poisson']:g}{k})"
    return "thickness (h = %.4f R0)" % p["thickness_over_R0"] if b == "thickness" else "membrane only"


def finest(runs, suffix):
    names = [f"refine{r}{suffix}" for r in REFINES if f"refine{r}{suffix}" in runs]
    return names[-1] if names else None


def run_lines(runs, summary):
    lines = ["diameters [um] at 0, 50, 100, 150, 200 pN (axial / transverse); wall time; most Newton iterations per load step"]
    for name, run in runs.items():
        d = at_marks(run)
        its = max(run["newton_iterations"][1:])
        summary["runs"][name] = dict(bending=label(run), nodes=run["parameters"]["nodes"], wall_seconds=run["wall_seconds"],
                                     converged=run["converged"], max_newton_iterations=its,
                                     diameters_at=dict(forces_pN=[0.0] + MARKS, **d))
        lines.append(f"  {name:22s} {label(run):40s} {run['parameters']['nodes']:5d} nodes  "
                     + "  ".join(f"{a:.3f}/{t:.3f}" for a, t in zip(d["axial"], d["transverse"]) if a is not None)
                     + f"  {run['wall_seconds']:6.1f} s  {its:2d} it  converged {run['converged']}")
    return lines


def differences(runs, pairs, title, summary, key):
    lines, out = [title], {}
    for a, b in pairs:
        if a not in runs or b not in runs:
            continue
        da, db = at_marks(runs[a]), at_marks(runs[b])
        out[f"{a}->{b}"] = {q: [y - x for x, y in zip(da[q][1:], db[q][1:]) if x is not None and y is not None]
                            for q in ("axial", "transverse")}
        if not out[f"{a}->{b}"]["axial"]:
            del out[f"{a}->{b}"]
            continue
        lines.append(f"  {a + ' -> ' + b:40s} axial " + " ".join(f"{v:+.4f}" for v in out[f"{a}->{b}"]["axial"])
                     + "  transverse " + " ".join(f"{v:+.4f}" for v in out[f"{a}->{b}"]["transverse"]))
    summary[key] = out
    return lines


def experiment_lines(runs, names, exp, summary):
    rows = {n: compare(runs[n], exp) for n in names}
    head = f"  {'quantity':10s} {'F [pN]':>7s} {'exp':>7s} {'bar':>11s}" + "".join(f" {n:>22s}" for n in names)
    lines = ["against Mills et al. 2004 [um] (model, model - exp; * outside the bar)", head]
    for i, r in enumerate(rows[names[0]]):
        cells = "".join(f" {rows[n][i]['model_um']:8.3f} {rows[n][i]['diff_um']:+7.3f}{' ' if rows[n][i]['within_bar'] else '*':5s}"
                        for n in names)
        lines.append(f"  {r['quantity']:10s} {r['force_pN']:7.1f} {r['experiment_um']:7.3f} {r['bar_lower_um']:5.2f}-{r['bar_upper_um']:<5.2f}" + cells)
    for n in names:
        for q in ("axial", "transverse"):
            rq = [r for r in rows[n] if r["quantity"] == q]
            lines.append(f"  {n:20s} {q:10s} diff {min(r['diff_um'] for r in rq):+.3f} .. {max(r['diff_um'] for r in rq):+.3f} um "
                         f"({min(r['diff_pct'] for r in rq):+.1f} .. {max(r['diff_pct'] for r in rq):+.1f} %), "
                         f"inside the bar at {sum(r['within_bar'] for r in rq)} of {len(rq)} forces")
    summary["experiment_rows"] = rows
    return lines


def write_csv(folder, summary):
    with open(os.path.join(folder, "rbc_stretch_bending_diameters.csv"), "w") as f:
        f.write("run,bending,nodes,quantity,force_pN,diameter_um\n")
        for name, s in summary["runs"].items():
            d = s["diameters_at"]
            for q in ("axial", "transverse"):
                for F, v in zip(d["forces_pN"], d[q]):
                    if v is not None:
                        f.write(f"{name},{s['bending']},{s['nodes']},{q},{F:g},{v:.6f}\n")
    with open(os.path.join(folder, "rbc_stretch_bending.csv"), "w") as f:
        f.write("run,quantity,force_pN,experiment_um,bar_lower_um,bar_upper_um,model_um,diff_um,diff_pct,within_bar\n")
        for name, rows in summary["experiment_rows"].items():
            for r in rows:
                f.write(f"{name},{r['quantity']},{r['force_pN']:.6g},{r['experiment_um']:.6g},{r['bar_lower_um']:.6g},"
                        f"{r['bar_upper_um']:.6g},{r['model_um']:.6g},{r['diff_um']:.6g},{r['diff_pct']:.4g},{int(r['within_bar'])}\n")


def plot(runs, exp, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    for q, c in (("axial", "C0"), ("transverse", "C3")):
        ax.plot(*zip(*exp[q]["mean"]), "o", color=c, label=f"Mills et al. 2004, {q} (mean and bar ends)")
        for k in ("lower", "upper"):
            ax.plot(*zip(*exp[q][k]), "_", color=c, ms=10)
    style = {"": ("k", "-"), "_direct": ("C2", "-"), "_direct_nu1": ("C1", "--"), "_membrane": ("gray", ":"),
             "_direct_k5e-20": ("C4", ":"), "_direct_k8e-19": ("C5", ":")}
    shown = [finest(runs, ""), "refine2_direct", finest(runs, "_direct"), finest(runs, "_direct_nu1"),
             "refine3_direct_k5e-20", "refine3_direct_k8e-19"]
    for name in [n for n in shown if n in runs]:
        run, suffix = runs[name], name[len("refineK"):]
        c, ls = style[suffix]
        if name == "refine2_direct":
            ls = "-."
        lab = f"capsflow {label(run)}, {run['parameters']['nodes']} nodes"
        ax.plot(run["forces_pN"], run["axial_um"], linestyle=ls, color=c, label=lab)
        ax.plot(run["forces_pN"], run["transverse_um"], linestyle=ls, color=c)
    ax.set_xlabel("force on each bead [pN]"); ax.set_ylabel("diameter [um]")
    ax.set_title("red cell in optical tweezers: bending by thickness or direct", fontsize=10)
    ax.legend(fontsize=7); ax.grid(alpha=0.3)
    fig.tight_layout(); fig.savefig(path, dpi=120)


def main():
    folder = sys.argv[1]
    runs, exp = load(folder), experiment()
    if not any(n.endswith("_direct") for n in runs):
        sys.exit(f"no direct-bending runs under {folder}")
    summary = {"runs": {}, "experiment": "Mills et al. 2004 (digitised in UvaCsl/HemoCell)"}
    lines = run_lines(runs, summary)
    direct = [f"refine{r}_direct" for r in REFINES]
    lines += differences(runs, list(zip(direct, direct[1:])), "direct bending, mesh convergence [um] at 50 .. 200 pN",
                         summary, "mesh_convergence_direct")
    lines += differences(runs, [(f"refine{r}", f"refine{r}_direct") for r in REFINES] + [("refine3_direct", "refine3_direct_nu1"),
                         ("refine4_direct", "refine4_direct_nu1"), ("refine3_direct", "refine3_direct_k5e-20"),
                         ("refine3_direct", "refine3_direct_k8e-19")],
                         "one model minus the other on the same mesh [um] at 50 .. 200 pN", summary, "model_differences")
    names = [n for n in (finest(runs, ""), finest(runs, "_direct"), finest(runs, "_direct_nu1")) if n]
    lines += experiment_lines(runs, names, exp, summary)
    text = "\n".join(lines)
    print(text)
    open(os.path.join(folder, "rbc_stretch_bending.txt"), "w").write(text + "\n")
    json.dump(summary, open(os.path.join(folder, "rbc_stretch_bending.json"), "w"), indent=1)
    write_csv(folder, summary)
    plot(runs, exp, os.path.join(folder, "rbc_stretch_bending.png"))


if __name__ == "__main__":
    main()
