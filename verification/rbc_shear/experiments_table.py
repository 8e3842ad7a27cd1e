#!/usr/bin/env python3
"""The red cell against the rheoscope experiments (experiments.sh): per run the membrane's frequency
f / gammadot (whole turns of alpha after the first quarter, table.py), the orientation's rate and the
motion (table.py's criterion: tank-treading if theta turns at < 5 % of alpha's rate, tumbling if at
> 50 %, intermediate between). Compared with
  - the tank-treading frequencies of Fischer & Korzeniewski 2015 at 28.9 mPa s: the median and the
    quartiles of the measured cells within a factor 1.3 of the run's shear rate;
  - the threshold stresses of Fischer & Korzeniewski 2013 and Abkarian et al. 2007: per viscosity,
    the model's bracket [largest stress that does not tank-tread, smallest that does] against the
    measured range;
  - the inclination of tank-treading cells of Fischer & Korzeniewski 2015 at 10.7 and 23.9 mPa s:
    the mean theta over the second half of each tank-treading run at those viscosities against the
    measured angles within a factor 1.5 of its shear rate.
Prints the three tables; writes experiments.{csv,json,png} into the run folder.

    /usr/bin/python3 verification/rbc_shear/experiments_table.py out/verification/rbc_shear_exp
"""
import csv
import glob
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import table as tb  # noqa: E402

REF = os.path.join(HERE, "..", "reference")


def read_ref(name):
    with open(os.path.join(REF, name)) as f:
        return list(csv.DictReader(ln for ln in f if not ln.startswith("#")))


def run_row(folder):
    s = json.load(open(os.path.join(folder, "summary.json")))
    ts = tb.timeseries(folder)
    t0 = 0.25 * ts["t"][-1]
    ra, rt = tb.slope(ts["t"], ts["alpha"], t0), tb.slope(ts["t"], ts["theta"], t0)
    rw, turns = tb.whole_turns(ts["t"], ts["alpha"], t0)
    mu, g = tb.cell_key(folder, "mu_plasma_mPa_s"), s["physical"]["shear_rate_per_s"]
    f = abs(rw) / (2 * math.pi) if rw is not None else float("nan")
    half = ts["t"] >= 0.5 * ts["t"][-1]
    th = ts["theta"][half] / math.pi
    th_mean = float(np.degrees(math.pi * ((th + 0.5) % 1.0 - 0.5).mean()))  # folded into (-90, 90] deg
    return dict(run=os.path.basename(folder), mu_out_mPa_s=mu, shear_rate_per_s=g, stress_Pa=mu * 1e-3 * g,
                G=s["G"], lambda_=s["lambda"], grid=s["grid"], markers=s["markers"], t_end=s["t"], wall_s=round(s["cost"]["wall_seconds"], 1),
                f_membrane_over_rate=f, membrane_turns=turns, omega_orientation_over_rate=abs(rt),
                orientation_over_membrane=abs(rt) / abs(ra), motion=tb.motion(ra, rt), theta_deg_mean_second_half=th_mean, **tb.ranges(ts, 0.5 * ts["t"][-1]))


def ttf_table(rows):
    exp = [(float(r["shear_rate"]), float(r["f_over_shear_rate"])) for r in read_ref("fischer2015_rbc_ttf_eta28.9.csv")]
    out = []
    print("| shear rate (1/s) | G | grid / markers | motion | f / γ̇ (model) | f / γ̇ measured: median [quartiles], cells within ×1.3 | model / median |")
    print("|---|---|---|---|---|---|---|")
    for r in sorted((r for r in rows if r["run"].startswith("ttf_")), key=lambda r: (r["shear_rate_per_s"], r["markers"])):
        g = r["shear_rate_per_s"]
        near = np.array([f for gg, f in exp if g / 1.3 <= gg <= g * 1.3])
        med, q1, q3 = (np.median(near), np.quantile(near, 0.25), np.quantile(near, 0.75)) if len(near) else (math.nan,) * 3
        out.append(dict(shear_rate_per_s=g, grid=r["grid"], markers=r["markers"], model=r["f_membrane_over_rate"], motion=r["motion"], measured_median=med,
                        measured_q1=q1, measured_q3=q3, measured_cells=int(len(near))))
        print(f"| {g:g} | {r['G']:.3f} | {r['grid']}³ / {r['markers']} | {r['motion']} | {r['f_membrane_over_rate']:.4f} | {med:.4f} [{q1:.4f}, {q3:.4f}], "
              f"{len(near)} | {r['f_membrane_over_rate'] / med:.2f} |")
    return out


def threshold_table(rows):
    exp = read_ref("rbc_tt_tb_threshold_fischer2013_abkarian2007.csv")
    out = []
    print("| η_out (mPa s) | grid / markers | runs: stress (Pa) → motion | model threshold bracket (Pa) | measured (Pa) |")
    print("|---|---|---|---|---|")
    for mu, markers in sorted({(r["mu_out_mPa_s"], r["markers"]) for r in rows if r["run"].startswith("thr")}):
        rs = sorted((r for r in rows if r["run"].startswith("thr") and r["mu_out_mPa_s"] == mu and r["markers"] == markers),
                    key=lambda r: r["stress_Pa"])
        below = [r["stress_Pa"] for r in rs if r["motion"] != "tank-treading"]
        above = [r["stress_Pa"] for r in rs if r["motion"] == "tank-treading"]
        lo, hi = (max(below) if below else None), (min(above) if above else None)
        meas = sorted(float(e["tau_threshold_Pa"]) for e in exp if abs(float(e["eta_out_mPa_s"]) - mu) < 0.5)
        src = sorted({e["source"] for e in exp if abs(float(e["eta_out_mPa_s"]) - mu) < 0.5})
        out.append(dict(mu_out_mPa_s=mu, grid=rs[0]["grid"], markers=markers, runs=[(r["stress_Pa"], r["motion"]) for r in rs],
                        model_lo=lo, model_hi=hi,
                        measured=meas, sources=src))
        runs = ", ".join(f"{r['stress_Pa']:.3g} → {r['motion']}" for r in rs)
        br = (f"[{lo:.3g}, {hi:.3g}]" if lo is not None and hi is not None else
              f"< {hi:.3g}" if hi is not None else f"> {lo:.3g}")
        print(f"| {mu:g} | {rs[0]['grid']}³ / {markers} | {runs} | {br} | {', '.join(f'{m:.3f}' for m in meas)} ({', '.join(src)}) |")
    return out


def inclination_table(rows):
    """The tank-treading runs at the viscosities of the inclination data: the mean inclination over
    the run's second half against the measured angles of the cells within a factor 1.5 of the rate."""
    exp = read_ref("fischer2015_rbc_inclination.csv")
    out = []
    print("| η_out (mPa s) | shear rate (1/s) | grid / markers | θ, model (deg, mean of the second half) | measured (deg): min … max, points within ×1.5 |")
    print("|---|---|---|---|---|")
    for r in sorted(rows, key=lambda r: (r["mu_out_mPa_s"], r["shear_rate_per_s"], r["markers"])):
        if r["motion"] != "tank-treading":
            continue
        mu, g = r["mu_out_mPa_s"], r["shear_rate_per_s"]
        near = [float(e[k]) for e in exp for k in e if k.startswith("angle") and e[k]
                and abs(float(e["eta_out_mPa_s"]) - mu) < 0.5 and g / 1.5 <= float(e["shear_rate"]) <= g * 1.5]
        if not near:
            continue
        out.append(dict(run=r["run"], mu_out_mPa_s=mu, shear_rate_per_s=g, markers=r["markers"], model_deg=r["theta_deg_mean_second_half"],
                        measured_min=min(near), measured_max=max(near), points=len(near)))
        print(f"| {mu:g} | {g:g} | {r['grid']}³ / {r['markers']} | {r['theta_deg_mean_second_half']:.1f} | {min(near):.1f} … {max(near):.1f}, {len(near)} |")
    return out


def plot(rows, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f, (a, b) = plt.subplots(1, 2, figsize=(12, 4.5))
    exp = np.array([(float(r["shear_rate"]), float(r["f_over_shear_rate"])) for r in read_ref("fischer2015_rbc_ttf_eta28.9.csv")])
    a.semilogx(exp[:, 0], exp[:, 1], "+", color="0.5", label="Fischer & Korzeniewski 2015, 28.9 mPa s (cells)")
    for fine, style, lab in ((False, "o-C3", "capsflow, 32³ / 642"), (True, "s--C1", "capsflow, 48³ / 2562")):
        tt = sorted((r for r in rows if r["run"].startswith("ttf_") and r["run"].endswith("_fine") == fine),
                    key=lambda r: r["shear_rate_per_s"])
        a.semilogx([r["shear_rate_per_s"] for r in tt], [r["f_membrane_over_rate"] for r in tt], style, label=lab)
    a.set_xlabel("shear rate (1/s)")
    a.set_ylabel("f / γ̇")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    ref = read_ref("rbc_tt_tb_threshold_fischer2013_abkarian2007.csv")
    for e in ref:
        b.loglog(float(e["eta_out_mPa_s"]), float(e["tau_threshold_Pa"]), "s" if e["source"] == "fischer2013" else "^",
                 color="0.4", ms=6)
    colour = {"tank-treading": "C2", "intermediate": "C1", "tumbling": "C0"}
    for r in rows:
        if r["run"].startswith("thr") and not r["run"].endswith("_fine"):
            b.loglog(r["mu_out_mPa_s"] * 1.04, r["stress_Pa"], "o", color=colour[r["motion"]], ms=7)
    for m, c in colour.items():
        b.plot([], [], "o", color=c, label=f"capsflow: {m}")
    b.plot([], [], "s", color="0.4", label="threshold, Fischer & Korzeniewski 2013")
    b.plot([], [], "^", color="0.4", label="threshold, Abkarian et al. 2007")
    b.set_xlabel("η_out (mPa s)")
    b.set_ylabel("shear stress η_out γ̇ (Pa)")
    b.legend(fontsize=7)
    b.grid(alpha=0.3, which="both")
    f.suptitle("A red cell (Skalak Gs = 2.5 µN/m, C = 50, κ = 2e-19 J, cytoplasm 6 mPa s) against rheoscope experiments", fontsize=9)
    f.tight_layout()
    f.savefig(os.path.join(out, "experiments.png.tmp.png"), dpi=110)
    os.replace(os.path.join(out, "experiments.png.tmp.png"), os.path.join(out, "experiments.png"))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "..", "out", "verification", "rbc_shear_exp")
    rows = [run_row(os.path.dirname(p)) for p in sorted(glob.glob(os.path.join(out, "*", "summary.json")))]
    if not rows:
        raise SystemExit(f"experiments_table: no finished runs in {out}")
    ttf = ttf_table(rows)
    print()
    thr = threshold_table(rows)
    print()
    inc = inclination_table(rows)
    with open(os.path.join(out, "experiments.json"), "w") as f:
        json.dump({"runs": rows, "ttf": ttf, "threshold": thr, "inclination": inc}, f, indent=1)
    with open(os.path.join(out, "experiments.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    plot(rows, out)


if __name__ == "__main__":
    main()
