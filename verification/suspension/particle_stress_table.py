#!/usr/bin/env python3
"""The particle stress of one neo-Hookean sphere (lambda = 1): the steady intrinsic viscosity
[eta] = S_xz / (mu gammadot V), N1/phi = S_xx - S_zz and N2/phi = S_zz - S_yy from the immersed
boundary (capsflow shear, 10a box, grid sequence; larger boxes at fixed spacing) and the boundary
integrals (capsflow bim, unbounded). Runs: run_particle_stress.sh.

  /usr/bin/python3 verification/suspension/particle_stress_table.py [--out out/verification/suspension/particle_stress]

Steady value of a run: the mean over its last 20 % (t >= 8 for t_end = 10, as capsflow's steady
values); its spread (max - min) and its drift (the mean over the last third of that window minus the
mean over its first third) say whether it stopped moving; for the BIM also the range over the second
half of the run (its mesh-bound oscillation at small G). The IB grid sequence is fitted with q(h) = q0 + c h^p (p free, and p = 1, p = 2 over the
finest grids); the box runs with q(L) = q_inf + c / L^3 (the decay of a stresslet's image field),
whose q_inf - q(10) moves the IB's q0 to an unbounded flow. Prints the tables (and keeps them in
OUT.txt); writes OUT.csv, OUT.json and OUT.png; --store copies the four into verification/results/suspension/.
"""
import csv
import glob
import json
import math
import os
import re
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(HERE, "..", "plots"))
from plot_common import write_table, pyplot, save_atomic  # noqa: E402

from tee import finish, table_args

RES = os.path.join(os.environ.get("VERIFICATION_OUT", os.path.join(ROOT, "out", "verification")), "suspension")
STEADY_FRACTION = 0.2
T_MIN = 8.0  # runs shorter than this are transients (the time-step checks)
QUANTS = ("eta", "N1", "N2")
LABEL = {"eta": "[eta] = S_xz/V", "N1": "N1/phi = S_xx - S_zz", "N2": "N2/phi = S_zz - S_yy"}
NODES = {2: 642, 3: 2562, 4: 10242, 5: 40962}
EINSTEIN = 2.5  # a rigid sphere's intrinsic viscosity, the limit G -> 0


def read_series(run):
    """t and the three quantities from a run's timeseries.csv (one body)."""
    t, q = [], {k: [] for k in QUANTS}
    with open(os.path.join(run, "timeseries.csv")) as f:
        for r in csv.DictReader(f):
            t.append(float(r["t"]))
            q["eta"].append(float(r["S_xz"]))
            q["N1"].append(float(r["S_xx"]) - float(r["S_zz"]))
            q["N2"].append(float(r["S_zz"]) - float(r["S_yy"]))
    return np.array(t), {k: np.array(v) for k, v in q.items()}


def steady(run):
    """Mean, spread and drift of each quantity over the last 20 % of the run, the range over its
    second half; None if the run is not complete."""
    fn = os.path.join(run, "summary.json")
    if not os.path.exists(fn) or json.load(open(fn)).get("status") != "completed":
        return None
    t, q = read_series(run)
    t0 = (1 - STEADY_FRACTION) * t[-1]
    w = t >= t0 - 1e-9
    if w.sum() < 5:
        return None
    tw = t[w]
    third = (tw[-1] - tw[0]) / 3
    first, last = tw <= tw[0] + third + 1e-9, tw >= tw[-1] - third - 1e-9
    out = {"t_end": float(t[-1]), "window": [float(tw[0]), float(tw[-1])]}
    for k in QUANTS:
        v = q[k][w]
        out[k] = float(v.mean())
        out[k + "_spread"] = float(v.max() - v.min())
        out[k + "_drift"] = float(v[last].mean() - v[first].mean())
        h2 = q[k][t >= 0.5 * t[-1] - 1e-9]
        out[k + "_half_range"] = [float(h2.min()), float(h2.max())]
    s = json.load(open(fn))
    out["wall_seconds"] = s["cost"]["wall_seconds"]
    out["max_abs_volume_change"] = s.get("max_abs_volume_change")
    out["D_steady"] = float(read_D(run, t0))
    return out


def read_D(run, t0):
    with open(os.path.join(run, "timeseries.csv")) as f:
        d = [float(r["D_xz"]) for r in csv.DictReader(f) if float(r["t"]) >= t0 - 1e-9]
    return sum(d) / len(d)


def fit_power(h, q):
    """q = q0 + c h^p by least squares (p free; Gauss-Newton from p = 1.5): q0, its standard
    error, p, its standard error; None with fewer than 4 points."""
    h, q = np.asarray(h, float), np.asarray(q, float)
    if len(h) < 4:
        return None
    try:
        from scipy.optimize import curve_fit
        popt, pcov = curve_fit(lambda x, q0, c, p: q0 + c * x ** p, h, q, p0=(q[-1], (q[0] - q[-1]) / h[0], 1.5), maxfev=20000)
        err = np.sqrt(np.diag(pcov))
        return {"q0": float(popt[0]), "q0_se": float(err[0]), "c": float(popt[1]), "p": float(popt[2]), "p_se": float(err[2])}
    except Exception as e:  # (no convergence)
        return {"error": str(e)}


def quad_fit(h, q):
    """q0 of q = q0 + a h + b h^2 (exact through three points, least squares through more)."""
    h, q = np.asarray(h, float), np.asarray(q, float)
    A = np.vstack([np.ones_like(h), h, h ** 2]).T
    return float(np.linalg.lstsq(A, q, rcond=None)[0][0])


def fit_fixed(h, q, p):
    """q = q0 + c h^p (p fixed) by least squares: q0, its standard error (from the residuals;
    None with two points), the largest residual."""
    h, q = np.asarray(h, float), np.asarray(q, float)
    A = np.vstack([np.ones_like(h), h ** p]).T
    coef, *_ = np.linalg.lstsq(A, q, rcond=None)
    res = q - A @ coef
    se = None
    if len(h) > 2:
        s2 = float(res @ res) / (len(h) - 2)
        se = float(math.sqrt(s2 * np.linalg.inv(A.T @ A)[0, 0]))
    return {"q0": float(coef[0]), "q0_se": se, "c": float(coef[1]), "max_residual": float(np.abs(res).max())}


def observed_orders(h, q):
    """The order from each three successive grids: log(dq1/dq2)/log(h ratio) (equal ratios assumed
    only approximately: the ratio of the two spacing steps is used)."""
    out = []
    for i in range(len(h) - 2):
        d1, d2 = q[i] - q[i + 1], q[i + 1] - q[i + 2]
        if d1 * d2 <= 0:
            out.append(None)
            continue
        # solve (h0^p - h1^p)/(h1^p - h2^p) = d1/d2 for p by bisection
        f = lambda p: (h[i] ** p - h[i + 1] ** p) / (h[i + 1] ** p - h[i + 2] ** p) - d1 / d2
        lo, hi = 0.05, 6.0
        if f(lo) * f(hi) > 0:
            out.append(None)
            continue
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
        out.append(0.5 * (lo + hi))
    return out


def main():
    a = table_args(RES, "particle_stress")

    ib = {}  # G -> [(n, refine, steady)]
    for d in glob.glob(os.path.join(a.runs, "ib", "g*_n*_r*")):
        m = re.search(r"g([0-9.]+)_n(\d+)_r(\d+)$", d)
        s = m and steady(d)
        if s:
            ib.setdefault(float(m.group(1)), []).append((int(m.group(2)), int(m.group(3)), s))
    box = {}  # (G, h cells per 10a) -> {L: steady}
    for d in glob.glob(os.path.join(a.runs, "ib_box", "g*_h*_box*")):
        m = re.search(r"g([0-9.]+)_h(\d+)_box(\d+)$", d)
        s = m and steady(d)
        if s:
            box.setdefault((float(m.group(1)), int(m.group(2))), {})[int(m.group(3))] = s
    bim = {}  # G -> {(refine, dt, t_end): steady or the series}
    bim_series = {}
    for d in glob.glob(os.path.join(a.runs, "bim", "g*_r*_dt*_t*")):
        m = re.search(r"g([0-9.]+)_r(\d+)_dt([0-9.]+)_t([0-9.]+)$", d)
        if not m or not os.path.exists(os.path.join(d, "summary.json")):
            continue
        key = (int(m.group(2)), float(m.group(3)), float(m.group(4)))
        bim_series.setdefault(float(m.group(1)), {})[key] = read_series(d)
        s = steady(d) if key[2] >= T_MIN else None
        if s:
            bim.setdefault(float(m.group(1)), {})[key] = s

    rows, fits, conf_rows, summary = [], [], [], []
    Gs = sorted(set(ib) | set(bim))
    # 1. every steady run
    print("steady values: mean over the last 20 % of each run (spread = max - min there; drift = last third - first third)")
    print("    G  solver         grid      " + "".join(f"{k:>9s} {'spread':>7s} {'drift':>8s}" for k in QUANTS) + "        D")
    for G in Gs:
        for n, r, s in sorted(ib.get(G, [])):
            lab = f"{n}^3/{NODES.get(r, r)}"
            print(f"{G:6g}  IB box 10a  {lab:>13s} " + "".join(f"{s[k]:9.4f} {s[k + '_spread']:7.4f} {s[k + '_drift']:+8.4f}" for k in QUANTS) + f" {s['D_steady']:8.4f}")
            rows.append({"G": G, "solver": "IB", "box": 10, "n": n, "h": 10 / n, "nodes": NODES.get(r), **{k: v for k, v in s.items() if k != "window"}})
        for (r, dt, te), s in sorted(bim.get(G, {}).items()):
            lab = f"{NODES.get(r, r)} dt {dt:g}"
            print(f"{G:6g}  BIM         {lab:>13s} " + "".join(f"{s[k]:9.4f} {s[k + '_spread']:7.4f} {s[k + '_drift']:+8.4f}" for k in QUANTS) + f" {s['D_steady']:8.4f}")
            rows.append({"G": G, "solver": "BIM", "nodes": NODES.get(r), "dt": dt, **{k: v for k, v in s.items() if k != "window"}})
    print()

    # 2. the time step of the BIM: the halved-step runs against the full ones over their common times
    print("BIM time step: the quantities of the halved-step run against the run at the usual step (642 nodes)")
    dt_rows = []
    for G, runs in sorted(bim_series.items()):
        short = [(k, v) for k, v in runs.items() if k[2] < T_MIN]
        for (r, dt, te), (t, q) in short:
            full = [(k, v) for k, v in runs.items() if k[0] == r and k[2] > te and k[1] > dt]
            if not full:
                continue
            (_, dt2, _), (t2, q2) = full[0]
            for k in QUANTS:
                qi = np.interp(t, t2, q2[k])
                diff = float(np.abs(qi - q[k]).max())
                print(f"  G = {G:g}: {LABEL[k]:22s} max |dt {dt2:g} - dt {dt:g}| over t <= {te:g}: {diff:.2e} (value at t = {te:g}: {q[k][-1]:.5f})")
                dt_rows.append({"G": G, "quantity": k, "dt": dt, "dt_ref": dt2, "t_end": te, "max_abs_difference": diff})
    print()

    # 3. confinement: the box at fixed spacing
    print("confinement: the IB at fixed spacing h in boxes L = 10, 15, 20 a; fit q(L) = q_inf + c/L^3")
    conf = {}
    for (G, hn), runs in sorted(box.items()):
        if len(runs) < 3:
            continue
        Ls = sorted(runs)
        x = np.array([L ** -3.0 for L in Ls])
        line = f"  G = {G:<6g} h = 10a/{hn:<3d}"
        for k in QUANTS:
            y = np.array([runs[L][k] for L in Ls])
            A = np.vstack([np.ones_like(x), x]).T
            (qinf, c), *_ = np.linalg.lstsq(A, y, rcond=None)
            corr = float(qinf - runs[10][k])
            resid = float(np.abs(y - A @ np.array([qinf, c])).max())
            conf[(G, hn, k)] = corr
            line += f"  {k}: " + " ".join(f"{runs[L][k]:.4f}" for L in Ls) + f" -> inf {qinf:.4f} (corr {corr:+.4f}, resid {resid:.1e})"
            conf_rows.append({"G": G, "h_cells_per_10a": hn, "quantity": k, **{f"L{L}": runs[L][k] for L in Ls},
                              "q_inf": float(qinf), "correction_of_10a_box": corr, "max_residual": resid})
        print(line)
    print()

    # 4. the IB grid sequence: the fits of the sphere study (docs/validation/sphere.md), and the
    #    observed order of the IB's difference to the BIM
    print("IB grid sequence (10a box), h = 10a/n: q0 of q = q0 + a h + b h^2 through the three finest grids; its uncertainty the")
    print("spread of the other fits (least squares through the four finest, exact through the next three, linear through the two")
    print("finest); the free power law over all grids; the order of (IB + confinement - BIM 642) between successive grids")
    for G in Gs:
        seq = sorted(ib.get(G, []))
        if len(seq) < 4:
            continue
        h = np.array([10 / n for n, _, _ in seq])
        for k in QUANTS:
            q = np.array([s[k] for _, _, s in seq])
            f3 = quad_fit(h[-3:], q[-3:])
            others = {"quad_lsq_finest4": quad_fit(h[-4:], q[-4:]), "quad_next3": quad_fit(h[-4:-1], q[-4:-1]),
                      "linear_finest2": fit_fixed(h[-2:], q[-2:], 1.0)["q0"]}
            unc = max(abs(v - f3) for v in others.values())
            free = fit_power(h, q)
            corr64, corr32 = conf.get((G, 64, k)), conf.get((G, 32, k))
            b = next((s2[k] for (r, dt, te), s2 in sorted(bim.get(G, {}).items()) if r == 2), None)
            err_orders = None
            if b is not None and corr64 is not None:
                e = q + corr64 - b
                err_orders = [float(math.log(e[i] / e[i + 1]) / math.log(h[i] / h[i + 1])) if e[i] * e[i + 1] > 0 else None
                              for i in range(len(e) - 1)]
            fr = {"G": G, "quantity": k, "grids": [n for n, _, _ in seq], "values": q.tolist(), "q0": f3, "q0_uncertainty": unc,
                  "other_fits": others, "free": free, "error_orders_vs_bim": err_orders,
                  "confinement_h64": corr64, "confinement_h32": corr32}
            fits.append(fr)
            print(f"  G = {G:<6g} {LABEL[k]:22s} " + " ".join(f"{v:.4f}" for v in q) + f"  q0 = {f3:.4f} +- {unc:.4f}"
                  + (f"; free: q0 = {free['q0']:.4f}, p = {free['p']:.2f} +- {free['p_se']:.2f}" if free and "q0" in free and abs(free['p_se']) < 1 else "; free: -")
                  + ("; orders vs BIM " + " ".join(f"{o:.2f}" if o is not None else "-" for o in err_orders) if err_orders else ""))
    print()

    # 5. the comparison: IB extrapolated (+ confinement) against the BIM
    print("comparison: IB q0 (10a box) + confinement (h = 10a/64; uncertainty: the fits' spread + the correction's change")
    print("from h = 10a/32 to 10a/64) against the BIM (unbounded)")
    print("    G  quantity                IB 160^3    IB q0 (10a)     conf.   IB unbounded         BIM 642  BIM 2562   IB-BIM    in unc.")
    for G in Gs:
        for k in QUANTS:
            fr = next((f for f in fits if f["G"] == G and f["quantity"] == k), None)
            b = bim.get(G, {})
            b642 = next((s[k] for (r, dt, te), s in sorted(b.items()) if r == 2), None)
            b2562 = next((s[k] for (r, dt, te), s in sorted(b.items()) if r == 3), None)
            if not fr:
                continue
            corr, c32 = fr["confinement_h64"], fr["confinement_h32"]
            unb = fr["q0"] + corr if corr is not None else None
            unc = fr["q0_uncertainty"] + (abs(c32 - corr) if (corr is not None and c32 is not None) else 0.0)
            ref = b2562 if b2562 is not None else b642
            diff = (unb - ref) if (unb is not None and ref is not None) else None
            f = lambda x, w=9, p=4: f"{x:{w}.{p}f}" if x is not None else f"{'-':>{w}s}"
            print(f"{G:6g}  {LABEL[k]:22s} {f(fr['values'][-1])}  {f(fr['q0'])} +- {fr['q0_uncertainty']:.4f} {f(corr, 7)}"
                  f"  {f(unb)} +- {unc:.4f}   {f(b642)} {f(b2562)} {f(diff, 8)}    " + ("yes" if diff is not None and abs(diff) <= unc else "no"))
            summary.append({"G": G, "quantity": k, "ib_finest": fr["values"][-1], "ib_finest_grid": fr["grids"][-1],
                            "ib_q0_box10": fr["q0"], "ib_q0_fit_uncertainty": fr["q0_uncertainty"], "confinement_correction": corr,
                            "ib_unbounded": unb, "ib_unbounded_uncertainty": unc, "bim_642": b642, "bim_2562": b2562,
                            "ib_minus_bim": diff, "within_uncertainty": (abs(diff) <= unc) if diff is not None else None,
                            "small_G_limit": EINSTEIN if k == "eta" else 0.0})
    print()
    # 6. the small-G limit of the BIM
    b = [(G, next(s for (r, dt, te), s in sorted(bim[G].items()) if r == 2)) for G in sorted(bim) if any(r == 2 for r, _, _ in bim[G])]
    lim = {}
    if len(b) >= 2:
        (g1, s1), (g2, s2) = b[0], b[1]
        # [eta] = eta0 + c G^2 (even in the shear rate), N1, N2 = c G + ... (odd): through the two smallest G
        e0 = (s1["eta"] * g2 ** 2 - s2["eta"] * g1 ** 2) / (g2 ** 2 - g1 ** 2)
        lim = {"G": [g1, g2], "eta_0_from_a_plus_bG2": e0, "N1_over_G": [s1["N1"] / g1, s2["N1"] / g2],
               "N2_over_G": [s1["N2"] / g1, s2["N2"] / g2]}
        print(f"BIM small-G limit: [eta] = e0 + c G^2 through G = {g1:g}, {g2:g}: e0 = {e0:.4f} (Einstein 2.5);"
              f" N1/(phi G) = {s1['N1'] / g1:.2f}, {s2['N1'] / g2:.2f}; N2/(phi G) = {s1['N2'] / g1:.2f}, {s2['N2'] / g2:.2f}")
        print()

    write_table(a.out, rows, {"dt_check": dt_rows, "confinement": conf_rows, "fits": fits, "comparison": summary,
                              "bim_small_G": lim, "steady_fraction": STEADY_FRACTION,
                              "note": "stresslets over mu gammadot V; N1, N2 per unit volume fraction; IB: 10a box, walls at z = +-5a, periodic x, y; BIM: unbounded"})
    plot(a.out, Gs, ib, bim, summary, fits, bim_series)
    finish(a, ROOT)


def plot(out, Gs, ib, bim, summary, fits, bim_series):
    plt = pyplot()
    if plt is None:
        return
    fig, ax = plt.subplots(2, 3, figsize=(15, 8.4))
    grids = sorted({n for G in ib for n, _, _ in ib[G]})
    cmap = plt.get_cmap("viridis")
    for j, k in enumerate(QUANTS):
        x = ax[0, j]
        for i, n in enumerate(grids):
            pts = sorted((G, s[k]) for G in ib for nn, _, s in ib[G] if nn == n)
            x.plot(*zip(*pts), "s--", ms=4, lw=0.8, color=cmap(i / max(1, len(grids) - 1)), label=f"IB {n}$^3$ (box 10a)")
        pts = sorted((r["G"], r["ib_unbounded"]) for r in summary if r["quantity"] == k and r["ib_unbounded"] is not None)
        if pts:
            sel = sorted((r for r in summary if r["quantity"] == k and r["ib_unbounded"] is not None), key=lambda r: r["G"])
            lo = [r["ib_unbounded"] - r["ib_unbounded_uncertainty"] for r in sel]
            hi = [r["ib_unbounded"] + r["ib_unbounded_uncertainty"] for r in sel]
            g = [p[0] for p in pts]
            x.fill_between(g, lo, hi, color="C1", alpha=0.25)
            x.plot(*zip(*pts), "D-", color="C1", ms=5, label="IB h → 0, unbounded")
        for r, mk, lab in ((2, "o-", "BIM 642"), (3, "^", "BIM 2562")):
            pts = sorted((G, s[k]) for G in bim for (rr, _, _), s in bim[G].items() if rr == r)
            if pts:
                x.plot(*zip(*pts), mk, color="k" if r == 2 else "C3", ms=6, lw=1.5, label=lab)
        if k == "eta":
            x.axhline(EINSTEIN, color="gray", ls=":", label="Einstein 5/2 (G → 0)")
        x.set_xscale("log")
        x.set_xlabel("G = μγ̇a/(Eh)")
        x.set_title(LABEL[k])
        x.legend(fontsize=7)
    # the IB's difference to the BIM against h, and the BIM's time series
    x = ax[1, 0]
    for i, G in enumerate(Gs):
        b = next((s["eta"] for (r, _, _), s in sorted(bim.get(G, {}).items()) if r == 2), None)
        seq = sorted(ib.get(G, []))
        if b is None or not seq:
            continue
        x.loglog([10 / n for n, _, _ in seq], [s["eta"] - b for _, _, s in seq], "o-", color=f"C{i}", label=f"G = {G:g}")
    hh = np.array([0.06, 0.35])
    x.loglog(hh, 3.0 * hh, "k:", lw=1, label="∝ h")
    x.loglog(hh, 10 * hh ** 2, "k--", lw=1, label="∝ h²")
    x.set_xlabel("h / a")
    x.set_ylabel("[η]: IB (box 10a) − BIM 642")
    x.set_title("the IB's excess over the unbounded BIM")
    x.legend(fontsize=7)
    for j, k in ((1, "eta"), (2, "N1")):
        x = ax[1, j]
        for i, G in enumerate(Gs):
            for (r, dt, te), (t, q) in sorted(bim_series.get(G, {}).items()):
                if te >= T_MIN:
                    x.plot(t, q[k], "-" if r == 2 else "--", color=f"C{i}", lw=1.2, label=f"BIM {NODES.get(r)}, G = {G:g}")
            seq = sorted(ib.get(G, []))
        x.set_xlabel("γ̇t")
        x.set_title(f"BIM: {LABEL[k]} against time")
        x.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    save_atomic(fig, out + ".png", dpi=75)


if __name__ == "__main__":
    main()
