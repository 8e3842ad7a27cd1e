#!/usr/bin/env python3
"""Two equal neo-Hookean capsules crossing in simple shear (G = 0.05, lambda = 1): the relative
trajectory dz(dx) of the centroids (dx = x1 - x0, dz = z1 - z0, body 1 starting upstream and above)
from the boundary integrals (capsflow bim, unbounded) and the immersed boundary (capsflow shear:
grids, boxes, the start, G, the contact range), against the published curve of Lac, Morel &
Barthes-Biesel (2007, digitised by Huet) and Huet's own Basilisk run of that case
(verification/reference/incoming/). Runs: run_two_capsules.sh.

  /usr/bin/python3 verification/suspension/two_capsules_table.py [--out out/verification/suspension/two_capsules]

Lengths over the capsule diameter 2a. For each run: dz at the start, its dip before the crossing,
its peak, dz at dx/2a = 3 and 3.6 (where the published curve has reached its plateau) and at the end,
the net shift dz(dx/2a = 3.6) - dz0, the smallest gap between the membranes (IB), and the largest and
RMS difference to the published points in the range the run covers. The IB's shift, peak and plateau on
the grid sequence are extrapolated as in the sphere study (q0 + a h + b h^2 through the three finest
grids, the spread of the other fits as the uncertainty). Prints the table (and keeps it in
OUT.txt); writes OUT.csv, OUT.json and OUT.png; --store copies the four into
verification/results/suspension/.
"""
import csv
import glob
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(HERE, "..", "plots"))
from plot_common import write_table, pyplot, save_atomic  # noqa: E402

from tee import finish, table_args

RES = os.path.join(os.environ.get("VERIFICATION_OUT", os.path.join(ROOT, "out", "verification")), "suspension")
REF = os.path.join(ROOT, "verification", "reference", "incoming")
LAC = os.path.join(REF, "lac2007_two_capsules_nh_fig4b_dz_dx.csv")
HUET = os.path.join(REF, "huet_basilisk_two_capsules_lac2007_case_dz_dx_t.csv")
X_PLATEAU = (3.0, 3.6)  # dx/2a where the published curve is on its plateau (0.554, 0.546)


def read_pair(run):
    """t, dx/2a, dz/2a (body 1 minus body 0), the smallest gap between the bodies at each output
    (None if not written), from a run's timeseries.csv."""
    by_t = {}
    with open(os.path.join(run, "timeseries.csv")) as f:
        for r in csv.DictReader(f):
            b = int(r["body"])
            t = float(r["t"])
            gap = float(r["min_gap"]) if r.get("min_gap") not in (None, "", "nan") else None
            if gap is not None and gap > 1e299:  # (not measured: the boundary integrals)
                gap = None
            by_t.setdefault(t, {})[b] = (float(r["centroid_x"]), float(r["centroid_z"]), gap)
    t, dx, dz, gap = [], [], [], []
    for tt in sorted(by_t):
        if 0 in by_t[tt] and 1 in by_t[tt]:
            (x0, z0, g0), (x1, z1, g1) = by_t[tt][0], by_t[tt][1]
            t.append(tt)
            dx.append((x1 - x0) / 2)
            dz.append((z1 - z0) / 2)
            gap.append(min(g for g in (g0, g1) if g is not None) if (g0 is not None or g1 is not None) else np.nan)
    return np.array(t), np.array(dx), np.array(dz), np.array(gap)


def read_csv(fn, cols):
    with open(fn) as f:
        rows = list(csv.DictReader(f))
    return [np.array([float(r[c]) for r in rows]) for c in cols]


def dz_at(dx, dz, x):
    """dz where the trajectory (dx increasing after the start) passes dx = x; None if not reached."""
    if not (dx.min() <= x <= dx.max()):
        return None
    i = int(np.argmax(dx >= x))
    if i == 0:
        return float(dz[0])
    return float(dz[i - 1] + (dz[i] - dz[i - 1]) * (x - dx[i - 1]) / (dx[i] - dx[i - 1]))


def quad_fit(h, q):
    """q0 of q = q0 + a h + b h^2 (exact through three points, least squares through more)."""
    A = np.vstack([np.ones_like(h), h, h ** 2]).T
    return float(np.linalg.lstsq(A, np.asarray(q, float), rcond=None)[0][0])


def linear_fit(h, q):
    A = np.vstack([np.ones_like(h), h]).T
    return float(np.linalg.lstsq(A, np.asarray(q, float), rcond=None)[0][0])


def metrics(t, dx, dz, gap, lac):
    pre = dx < 0
    m = {"t_end": float(t[-1]), "dx_end": float(dx[-1]), "dz0": float(dz[0]), "dz_end": float(dz[-1])}
    if pre.any():
        i = int(np.argmin(np.where(pre, dz, np.inf)))
        m.update(dz_dip=float(dz[i]), dx_dip=float(dx[i]))
    j = int(np.argmax(dz))
    m.update(dz_peak=float(dz[j]), dx_peak=float(dx[j]))
    for x in X_PLATEAU:
        m[f"dz_at_{x:g}"] = dz_at(dx, dz, x)
    m["shift"] = (m[f"dz_at_{X_PLATEAU[1]:g}"] - m["dz0"]) if m[f"dz_at_{X_PLATEAU[1]:g}"] is not None else None
    m["min_gap"] = float(np.nanmin(gap)) if np.isfinite(gap).any() else None
    # against the published points in the run's range of dx
    lx, lz = lac
    sel = (lx >= dx.min()) & (lx <= dx.max())
    if sel.any():
        d = np.array([dz_at(dx, dz, x) for x in lx[sel]]) - lz[sel]
        m.update(lac_points=int(sel.sum()), lac_max_abs_diff=float(np.abs(d).max()), lac_rms_diff=float(np.sqrt((d ** 2).mean())),
                 lac_diffs=[float(v) for v in d])
    return m


def main():
    a = table_args(RES, "two_capsules")
    lac = read_csv(LAC, ["dx_over_2a", "dz_over_2a"])
    ht, hx, hz = read_csv(HUET, ["t_gammadot", "dx_over_2a", "dz_over_2a"])

    runs = {}
    for d in sorted(glob.glob(os.path.join(a.runs, "bim", "*")) + glob.glob(os.path.join(a.runs, "ib", "*"))):
        fn = os.path.join(d, "summary.json")
        if not os.path.exists(fn):
            continue
        s = json.load(open(fn))
        name = ("BIM " if "/bim/" in d else "IB ") + os.path.basename(d)
        runs[name] = (s, read_pair(d))
    rows = []
    hdr = ("run", "status", "t_end", "dx_end", "dz0", "dz_dip", "dx_dip", "dz_peak", "dx_peak", "dz_at_3", "dz_at_3.6", "dz_end",
           "shift", "min_gap", "lac_max_abs_diff", "lac_rms_diff", "bim_max_abs_diff")
    refm = {"Lac et al. 2007 (digitised)": metrics(np.arange(len(lac[0])), lac[0], lac[1], np.full(len(lac[0]), np.nan), lac),
            "Huet (Basilisk, G = 0.45, prestress 0.05)": metrics(ht, hx, hz, np.full(len(ht), np.nan), lac)}
    refm["Lac et al. 2007 (digitised)"]["t_end"] = None
    print("lengths over 2a; shift = dz(dx/2a = 3.6) - dz0; max|d|, rms: against the published points in the run's range;")
    print("vs BIM: the largest |dz - dz_BIM| over the range of dx both cover (BIM: the scene's run at dt = 0.004); min_gap in a (IB: between markers of the two bodies, capped at 0.5 a; BIM: not measured)")
    print(f"{'run':44s} {'t_end':>5s} {'dx_end':>6s} {'dz0':>6s} {'dip':>6s} {'@dx':>6s} {'peak':>6s} {'@dx':>6s}"
          f" {'dz(3)':>6s} {'dz(3.6)':>7s} {'dz_end':>6s} {'shift':>6s} {'gap':>6s} {'max|d|':>7s} {'rms':>6s} {'vs BIM':>7s}")
    f = lambda x, w=6, p=3: f"{x:{w}.{p}f}" if isinstance(x, (int, float)) and x is not None else f"{'-':>{w}s}"
    # the reference for the other runs: the BIM from the scene's start at the usual step
    bref = runs.get("BIM r2_dt0.004_t18")

    def vs_bim(dx, dz):
        """The largest |dz - dz_BIM| over the dx both cover (dx increasing)."""
        if bref is None:
            return None
        _, bx, bz, _ = bref[1]
        lo, hi = max(dx.min(), bx.min()), min(dx.max(), bx.max())
        xs = np.linspace(lo, hi, 200)
        return float(max(abs(dz_at(dx, dz, x) - dz_at(bx, bz, x)) for x in xs))

    table = [(k, v, "published" if "Lac" in k else "other code") for k, v in refm.items()] + \
            [(k, metrics(*p, lac), s.get("status")) for k, (s, p) in runs.items()]
    refm["Lac et al. 2007 (digitised)"]["bim_max_abs_diff"] = vs_bim(lac[0], lac[1])
    refm["Huet (Basilisk, G = 0.45, prestress 0.05)"]["bim_max_abs_diff"] = vs_bim(hx, hz)
    for name, (s, p) in runs.items():
        next(m for k, m, _ in table if k == name)["bim_max_abs_diff"] = vs_bim(p[1], p[2])
    for name, m, status in table:
        print(f"{name[:44]:44s} {f(m.get('t_end'), 5, 1)} {f(m['dx_end'], 6, 2)} {f(m['dz0'])} {f(m.get('dz_dip'))} {f(m.get('dx_dip'), 6, 2)}"
              f" {f(m['dz_peak'])} {f(m['dx_peak'], 6, 2)} {f(m['dz_at_3'])} {f(m['dz_at_3.6'], 7)} {f(m['dz_end'])} {f(m['shift'])}"
              f" {f(m['min_gap'], 6, 3)} {f(m.get('lac_max_abs_diff'), 7)} {f(m.get('lac_rms_diff'))} {f(m.get('bim_max_abs_diff'), 7)}")
        rows.append({"run": name, "status": status, **{k: m.get(k) for k in hdr if k not in ("run", "status")},
                     "wall_seconds": runs[name][0]["cost"]["wall_seconds"] if name in runs else None})
    print()
    # the IB grid sequence
    seq = []
    for name, (s, p) in runs.items():
        if name.startswith("IB g0.05_h") and name.endswith("_box20x10x20"):
            hn = int(name.split("_h")[1].split("_")[0])
            m = metrics(*p, lac)
            if m["shift"] is not None and s.get("status") == "completed":
                seq.append((hn, m))
    seq.sort()
    fit = {}
    if len(seq) >= 3:
        h = np.array([10 / hn for hn, _ in seq])
        print("IB grid sequence (box 20x10x20): q0 of q = q0 + a h + b h^2 through the three finest grids, its uncertainty the")
        print("spread of the other fits (least squares through all, exact through the next three, linear through the two finest)")
        for key in ("shift", "dz_peak", "dz_at_3.6"):
            y = np.array([m[key] for _, m in seq])
            q0 = quad_fit(h[-3:], y[-3:])
            others = {"linear_finest2": linear_fit(h[-2:], y[-2:])}
            if len(seq) >= 4:
                others.update(quad_lsq_all=quad_fit(h, y), quad_next3=quad_fit(h[-4:-1], y[-4:-1]))
            unc = max(abs(v - q0) for v in others.values())
            fit[key] = {"h": h.tolist(), "values": y.tolist(), "q0": q0, "q0_uncertainty": unc, "other_fits": others}
            txt = ""
            if len(seq) >= 4:  # the free power law q0 + c h^p through all grids
                try:
                    from scipy.optimize import curve_fit
                    popt, pcov = curve_fit(lambda x, s0, c, p: s0 + c * x ** p, h, y, p0=(y[-1], (y[0] - y[-1]) / h[0], 1.5), maxfev=20000)
                    fit[key]["power_law"] = {"q0": float(popt[0]), "q0_se": float(np.sqrt(pcov[0, 0])), "p": float(popt[2]),
                                             "p_se": float(np.sqrt(pcov[2, 2]))}
                    txt = f"; power law q0 + c h^p: q0 = {popt[0]:.4f} +- {np.sqrt(pcov[0, 0]):.4f}, p = {popt[2]:.2f} +- {np.sqrt(pcov[2, 2]):.2f}"
                except Exception as e:  # (no convergence)
                    fit[key]["power_law"] = {"error": str(e)}
            print(f"  {key:10s} " + " ".join(f"h=10a/{hn}: {m[key]:.4f}" for hn, m in seq) + f"  -> q0 = {q0:.4f} +- {unc:.4f}" + txt)
        print()
    write_table(a.out, rows, {"ib_grid_fit": fit, "lac_points": {"dx_over_2a": lac[0].tolist(), "dz_over_2a": lac[1].tolist()},
                              "note": "lengths over 2a; dx = x1 - x0, dz = z1 - z0 (body 1 starts upstream, above); "
                                      "the published curve's capillary number and prestress are not confirmed (verification/reference/incoming/README.md)"})
    plot(a.out, runs, lac, (hx, hz), seq, fit)
    finish(a, ROOT)


def plot(out, runs, lac, huet, seq, fit=None):
    plt = pyplot()
    if plt is None:
        return
    fig, ax = plt.subplots(2, 2, figsize=(13, 8.4))
    panels = [
        ("the solvers: BIM (unbounded) and the IB grids (box 20a x 10a x 20a)",
         lambda n: n.startswith("BIM") or (n.startswith("IB g0.05_h") and n.endswith("_box20x10x20"))),
        ("the IB's box at h = 10a/48 (lx x ly x lz; walls at z = ±lz/2)",
         lambda n: n.startswith("IB g0.05_h48_box") and not n.endswith(("_dx8", "_contact1"))),
        ("the IB at h = 10a/48: G, the start dx0 = -8a, the contact range",
         lambda n: n.startswith("IB") and ("_h48_" in n) and (not n.startswith("IB g0.05_h48_box") or n.endswith(("_dx8", "_contact1", "box20x10x20")))),
    ]
    for k, (title, pick) in enumerate(panels):
        x = ax.flat[k]
        x.plot(*lac, "ko", mfc="none", ms=6, label="Lac et al. 2007 (digitised; Ca, prestress unconfirmed)")
        x.plot(*huet, "-", color="gray", lw=2.5, alpha=0.5, label="Huet, Basilisk (G = 0.45, prestress 0.05)")
        for i, (name, (s, (t, dx, dz, gap))) in enumerate(sorted(runs.items())):
            if not pick(name):
                continue
            if name == "BIM r2_dt0.004_t18":
                x.plot(dx, dz, "k-", lw=2.2, label=name + " (the reference)")
            elif name.startswith("BIM"):
                x.plot(dx, dz, ":", lw=1.5, label=name)
            else:
                x.plot(dx, dz, "--", lw=1.2, label=name)
        x.set_xlabel("Δx / 2a")
        x.set_ylabel("Δz / 2a")
        x.set_title(title, fontsize=9)
        x.set_xlim(-4.2, 6)
        x.legend(fontsize=6)
    x = ax.flat[3]
    if seq:
        h = [10 / hn for hn, _ in seq]
        x.plot(h, [m["shift"] for _, m in seq], "s-", label="IB shift, box 20x10x20")
        x.plot(h, [m["dz_peak"] - m["dz0"] for _, m in seq], "^-", label="IB peak − dz0")
    if "BIM r2_dt0.004_t18" in runs:
        m = metrics(*runs["BIM r2_dt0.004_t18"][1], lac)
        x.axhline(m["shift"], color="C0", lw=1.5, label="BIM shift")
        x.axhline(m["dz_peak"] - m["dz0"], color="C1", lw=1.5, label="BIM peak − dz0")
    for key, col, off in (("shift", "C0", 0.0), ("dz_peak", "C1", -0.25)):
        fr = fit.get(key) if fit else None
        if fr:
            x.errorbar([0.004], [fr["q0"] + off], yerr=[fr["q0_uncertainty"]], fmt="o", color=col, capsize=3,
                       label=f"IB h → 0 ({'shift' if key == 'shift' else 'peak − dz0'})")
    x.axhline(lac[1][-1] - lac[1][0], color="C3", ls="--", label="Lac et al. plateau − start")
    x.set_xlim(left=0)
    x.set_xlabel("h / a")
    x.set_ylabel("over 2a")
    x.set_title("net shift dz(Δx/2a = 3.6) − dz0 and the peak, against the grid", fontsize=9)
    x.legend(fontsize=7)
    fig.tight_layout()
    save_atomic(fig, out + ".png", dpi=75)


if __name__ == "__main__":
    main()
