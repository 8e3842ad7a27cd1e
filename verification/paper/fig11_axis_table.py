"""Table of the Fig. 11 searches of fig11_axis.sh: the bracket of the critical G per grid and
criterion, every run's class by both criteria, and the critical G with an uncertainty covering the
criteria and the grids. Prints the table; writes RES/figures/fig11_axis.{csv,json} and a plot of the
axis angle of the runs nearest the threshold (fig11_axis.png); for another lambda
fig11_axis_L<lambda>.{csv,json,png}.

    /usr/bin/python3 verification/paper/fig11_axis_table.py [LAMBDA]   (default 1)
"""
import csv
import glob
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import paperlib as pl  # noqa: E402

RES = pl.RES


LAM = sys.argv[1] if len(sys.argv) > 1 else "1"
STEM = "fig11_axis" if LAM == "1" else f"fig11_axis_L{LAM}"


def main():
    rows, brackets = [], []
    for path in sorted(glob.glob(os.path.join(RES, "figures", f"bisection_L{LAM}_*_t100*.json"))):
        rec = json.load(open(path))
        crit = "theta [20, 100]" if "_axis" not in path else f"axis [{re.search(r'_axis([0-9.]+)', path).group(1)}, 100]"
        b = rec.get("bracket")
        lo = float(b["lo"]) if b else None
        hi = float(b["hi"]) if b else None
        brackets.append({"grid": rec["tag"], "criterion": crit, "lo": lo, "hi": hi, "converged": rec.get("converged"),
                         "undecided": ";".join(rec.get("undecided", [])), "note": rec.get("note", "")})
    print(f"{'grid':8s} {'criterion':18s} {'tumbles at':>11s} {'swings at':>11s}  note")
    for b in brackets:
        print(f"{b['grid']:8s} {b['criterion']:18s} {b['lo'] or '-':>11} {b['hi'] or '-':>11}  "
              f"{'undecided: ' + b['undecided'] if b['undecided'] else ''} {b['note']}")
    los = [b["lo"] for b in brackets if b["lo"]]
    his = [b["hi"] for b in brackets if b["hi"]]
    if los and his:
        g_lo, g_hi = min(los), max(his)
        print(f"critical G over every grid and criterion: in [{g_lo:g}, {g_hi:g}] = {0.5 * (g_lo + g_hi):.5f} +- "
              f"{0.5 * (g_hi - g_lo):.5f}")
    for d in sorted(glob.glob(os.path.join(RES, "runs", f"s0.9_G*_L{LAM}_*"))):
        r = pl.Run(d)
        if not r.summary or r.t_end < 100 - 1e-6:
            continue
        m = re.match(rf"s0\.9_G([0-9.e-]+)_L{re.escape(LAM)}_(\w+)", os.path.basename(d))
        th = pl.classify(r)
        ax20, ax60 = pl.classify_axis(r, 20), pl.classify_axis(r, 60)
        rows.append({"grid": m.group(2), "G": float(m.group(1)), "theta_20": th["motion"],
                     "theta_half_turns_after_20": th["flips_after_transient"], "axis_20": ax20["motion"],
                     "axis_span_20_over_pi": round(ax20.get("axis_span_over_pi", float("nan")), 4),
                     "axis_60": ax60["motion"], "axis_span_60_over_pi": round(ax60.get("axis_span_over_pi", float("nan")), 4),
                     "material_turn_60_over_pi": round(ax60.get("material_turn_over_pi", float("nan")), 3),
                     "min_axis_gap": round(ax20.get("min_axis_gap", float("nan")), 4), "wall_s": round(r.wall, 1)})
    rows.sort(key=lambda x: (x["grid"], x["G"]))
    print()
    for x in rows:
        print(f"{x['grid']:8s} G = {x['G']:<9g} theta: {x['theta_20']:9s} ({x['theta_half_turns_after_20']} half-turns)  "
              f"axis[20,100]: {x['axis_20']:9s} span {x['axis_span_20_over_pi']:.3f} pi  axis[60,100]: {x['axis_60']:9s} "
              f"span {x['axis_span_60_over_pi']:.3f} pi  material {x['material_turn_60_over_pi']:+.2f} pi  gap {x['min_axis_gap']}  "
              f"{x['wall_s']} s")
    out = os.path.join(RES, "figures")
    if rows:
        with open(os.path.join(out, STEM + ".csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
    json.dump({"lambda": float(LAM), "brackets": brackets, "runs": rows}, open(os.path.join(out, STEM + ".json"), "w"), indent=1)
    plot(rows, os.path.join(out, STEM + ".png"))


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharey=True)
    for ax, grid in zip(axes, sorted({x["grid"] for x in rows})):
        for x in [x for x in rows if x["grid"] == grid]:
            r = pl.Run(os.path.join(RES, "runs", f"s0.9_G{x['G']:g}_L{LAM}_{grid}"))
            ax.plot(r.t, r.col("axis_angle") / 3.141592653589793, lw=0.8, label=f"G = {x['G']:g} ({x['axis_60']})")
        ax_title = f"{grid}: distinct axis, b/a = 0.9, lambda = {LAM}"
        ax.set(title=ax_title, xlabel="shear time", ylabel="axis angle / pi")
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print("wrote", path)


if __name__ == "__main__":
    main()
