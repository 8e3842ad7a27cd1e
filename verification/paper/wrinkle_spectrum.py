#!/usr/bin/env python3
"""The wrinkles of Fig. 15 as a spectrum: which length scale do they have, and does it move with the
shell mesh? For every run of fig15_wrinkles.sh and every snapshot time, the deformed surface x is
written as a function of the material point's direction s on the unit sphere (the rest shapes are
maps of the unit sphere, meshes/shapes.cpp: the spheroid linear, the disk by eq. (74)), and each
component of x(s) - centroid is fitted by real spherical harmonics up to degree L (32 on the 2562-node
mesh, 64 on the 10242-node one). The power per
degree, P_l = sum_m |c_lm|^2 / (4 pi) (3-vector coefficients; sum_l P_l = mean |x - c|^2), is invariant under rigid rotations of the
body and under material rotations (tank-treading). At rest the spheroid has only l = 1; the shear
adds low degrees; buckling adds a band at high degree. Per run and time: the rms of the degrees 8..32
(the wrinkles' amplitude, units of a; both meshes resolve them), the power-weighted mean degree of
that band (its wavelength ~ 2 pi R / l), and on the finer mesh the rms above degree 32, which the
coarser mesh cannot hold: if the wrinkles are the physics, the band agrees on both meshes and
little lies above it. Prints the two meshes side by side; writes RES/figures/fig15_wrinkles.{csv,json,png}.

    /usr/bin/python3 verification/paper/wrinkle_spectrum.py [RES]          # ~5 min: the spectra, the table
    /usr/bin/python3 verification/paper/wrinkle_spectrum.py --table        # the table from the stored spectra
"""
import csv
import glob
import json
import math
import os
import sys
import tomllib

import numpy as np
from scipy.special import sph_harm

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "plots"))
import paperlib as pl  # noqa: E402
import render_shapes as rs  # noqa: E402
from plot_common import save_atomic  # noqa: E402

L_MAX = {3: 32, 4: 64}  # per shell mesh: 1089 / 4225 coefficients per component on 2562 / 10242 points
L_WRINKLE = 8  # the band 8 <= l <= 32 (both meshes): wavelengths below ~ 1 a on the unit-volume body
L_BAND_TOP = 32
TIMES = (0.0, 5.0, 10.0, 15.0, 20.0)
C0, C1, C2 = 0.2072, 2.0026, -1.1228  # meshes/shapes.hpp BiconcaveCoeffs


def rest_directions(X, scene):
    """The unit-sphere direction of each rest point X (lab frame): undo the centre, theta0 and the shape's map."""
    cap = scene["capsule"]
    th = cap.get("theta0", 0.0)
    Q = np.array([[math.cos(th), 0, -math.sin(th)], [0, 1, 0], [math.sin(th), 0, math.cos(th)]])  # rotation_about_y
    Y = (X - X.mean(axis=0)) @ Q  # Q^T (X - c), row-wise
    if cap["shape"] == "spheroid":
        b = cap["ratio"]
        R = (1.0 / b) ** (1.0 / 3.0)
        u = np.c_[Y[:, 0] / R, Y[:, 1] / R, Y[:, 2] / (b * R)]
    elif cap["shape"] == "biconcave":
        v1 = math.pi * (2 * C0 / 3 + 4 * C1 / 15 + 16 * C2 / 105)
        R = (4 * math.pi / 3 / v1) ** (1.0 / 3.0)
        r2 = (Y[:, 0] ** 2 + Y[:, 1] ** 2) / R**2
        u = np.c_[Y[:, 0] / R, Y[:, 1] / R, Y[:, 2] / (0.5 * R * (C0 + C1 * r2 + C2 * r2**2))]
    else:
        u = Y
    return u / np.linalg.norm(u, axis=1)[:, None]


def basis(u, L):
    """Real orthonormal spherical harmonics up to degree L at directions u: (n, (L+1)^2), degree of each column."""
    pol = np.arccos(np.clip(u[:, 2], -1, 1))
    az = np.arctan2(u[:, 1], u[:, 0])
    B = np.empty((len(u), (L + 1) ** 2))
    deg = np.empty((L + 1) ** 2, dtype=int)
    for l in range(L + 1):
        Y = sph_harm(np.arange(l + 1)[None, :], l, az[:, None], pol[:, None])  # m = 0..l
        k = l * l + l  # column of m = 0
        B[:, k] = Y[:, 0].real
        B[:, k + 1:k + l + 1] = math.sqrt(2) * Y[:, 1:].real
        B[:, k - l:k] = math.sqrt(2) * Y[:, :0:-1].imag
        deg[k - l:k + l + 1] = l
    return B, deg


def read_snapshot(path):
    """Deformed and rest positions of a snapshot's points."""
    g = rs.vtkXMLUnstructuredGridReader()
    g.SetFileName(path)
    g.Update()
    out = g.GetOutput()
    x = rs.vtk_to_numpy(out.GetPoints().GetData())
    d = out.GetPointData().GetArray("displacement")
    return x, x - (rs.vtk_to_numpy(d) if d is not None else 0.0)


def spectra(run_dir, times, scene, L):
    """{snapshot time: power per degree 0..L} for the snapshots at `times` (the basis is the rest
    mesh's, the same for every snapshot)."""
    snaps = {ts: p for ts, p in rs.snapshots(run_dir) if any(abs(ts - t) < 1e-6 for t in times)}
    if not snaps:
        return {}
    _, X = read_snapshot(next(iter(snaps.values())))
    B, deg = basis(rest_directions(X, scene), L)
    G = np.linalg.cholesky(B.T @ B)  # normal equations (BLAS-3; the points oversample the degrees 2.4x)
    out = {}
    for ts, path in sorted(snaps.items()):
        x, _ = read_snapshot(path)
        y = np.linalg.solve(G, B.T @ (x - x.mean(axis=0)))
        c = np.linalg.solve(G.T, y)
        # summed over the 3 components; sum_lm c^2 / (4 pi) = the surface mean of |x - centroid|^2
        out[ts] = np.bincount(deg, weights=(c**2).sum(axis=1), minlength=L + 1) / (4 * math.pi)
    return out


def describe(name):
    kind = "subdivision, K_b = " + name.split("Kb")[1].split("_")[0] if "Kb" in name else "6-node, by thickness"
    return ("b/a = 0.3" if name.startswith("s0.3") else "biconcave"), kind, int(name[-1])


def band_rms(P, lo, hi):
    return math.sqrt(sum(P[lo:hi + 1]))


def mesh_comparison(spec):
    """Per shape, bending and time (5, 20): the two meshes side by side. Prints the table."""
    out = []
    lo, hi, mid = L_WRINKLE, L_BAND_TOP, 2 * L_WRINKLE
    print(f"| shape | bending | γ̇t | rms l = {lo}…{hi}, refine 3 / 4 (a) | ratio | rms l = {mid}…{hi}, ratio 3 / 4 | "
          f"mean degree l = {lo}…{hi}, 3 / 4 | rms l > {hi} / rms l = {lo}…{hi}, refine 4 |")
    print("|---|---|---|---|---|---|---|---|")
    order = {"6-node, by thickness": 0, "subdivision, K_b = 4.44e-5": 1, "subdivision, K_b = 2e-4": 2,
             "subdivision, K_b = 0.001": 3}

    def rank(key):
        name, t = key.split("@")
        shape, kind, _ = describe(name)
        return (shape != "b/a = 0.3", order.get(kind, 9), float(t))

    for key in sorted(spec, key=rank):
        name, t = key.split("@")
        if not name.endswith("_n96r3") or t not in ("5", "20") or name[:-1] + "4@" + t not in spec:
            continue
        P3, P4 = np.array(spec[key]), np.array(spec[name[:-1] + "4@" + t])
        l = np.arange(L_BAND_TOP + 1)
        mean = [float((l[L_WRINKLE:] * P[L_WRINKLE:L_BAND_TOP + 1]).sum() / P[L_WRINKLE:L_BAND_TOP + 1].sum()) for P in (P3, P4)]
        shape, kind, _ = describe(name)
        r = {"shape": shape, "bending": kind, "t": float(t),
             "rms_8_32": [band_rms(P3, lo, hi), band_rms(P4, lo, hi)],
             "rms_16_32": [band_rms(P3, mid, hi), band_rms(P4, mid, hi)], "mean_degree_8_32": mean,
             "above_32_over_band_refine4": band_rms(P4, hi + 1, len(P4) - 1) / band_rms(P4, lo, hi)}
        out.append(r)
        print(f"| {shape} | {kind} | {t} | {r['rms_8_32'][0]:.4f} / {r['rms_8_32'][1]:.4f} | "
              f"{r['rms_8_32'][0] / r['rms_8_32'][1]:.2f} | {r['rms_16_32'][0] / r['rms_16_32'][1]:.2f} | "
              f"{mean[0]:.1f} / {mean[1]:.1f} | {r['above_32_over_band_refine4']:.3f} |")
    return out


def main():
    res = sys.argv[1] if len(sys.argv) > 1 else pl.RES
    if "--table" in sys.argv:  # the comparison again from the stored spectra
        with open(os.path.join(res if res != "--table" else pl.RES, "figures", "fig15_wrinkles.json")) as f:
            mesh_comparison(json.load(f)["spectra"])
        return
    rows, spec = [], {}
    for d in sorted(glob.glob(os.path.join(res, "runs", "*_G0.05_L1*_n96r[34]"))):
        name = os.path.basename(d)
        if not name.startswith(("s0.3", "bc")) or not os.path.exists(os.path.join(d, "capsule.pvd")):
            continue
        with open(os.path.join(d, "scene.toml"), "rb") as f:
            scene = tomllib.load(f)
        shape, kind, refine = describe(name)
        for t, P in spectra(d, TIMES, scene, L_MAX[refine]).items():
            l = np.arange(len(P))
            band = (l >= L_WRINKLE) & (l <= L_BAND_TOP)
            rows.append({"run": name, "shape": shape, "bending": kind, "refine": refine, "t": t,
                         "wrinkle_rms": math.sqrt(P[band].sum()),
                         "wrinkle_mean_degree": float((l[band] * P[band]).sum() / P[band].sum()),
                         "rms_above_band": math.sqrt(P[l > L_BAND_TOP].sum()) if len(P) > L_BAND_TOP + 1 else None})
            spec[f"{name}@{t:g}"] = P.tolist()
    comparison = mesh_comparison(spec)
    fig_dir = os.path.join(res, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    with open(os.path.join(fig_dir, "fig15_wrinkles.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(fig_dir, "fig15_wrinkles.json"), "w") as f:
        json.dump({"L_max": L_MAX, "band": [L_WRINKLE, L_BAND_TOP], "rows": rows, "mesh_comparison": comparison,
                   "spectra": spec}, f, indent=1)
    plot(spec, os.path.join(fig_dir, "fig15_wrinkles.png"))


def plot(spectra, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f, axs = plt.subplots(2, 4, figsize=(19, 8), sharey=True)
    kinds = ["6-node, by thickness", "subdivision, K_b = 4.44e-5", "subdivision, K_b = 2e-4", "subdivision, K_b = 0.001"]
    for i, shape in enumerate(("b/a = 0.3", "biconcave")):
        for j, kind in enumerate(kinds):
            a = axs[i, j]
            for key, P in spectra.items():
                name, t = key.split("@")
                s, k, refine = describe(name)
                if s != shape or k != kind or float(t) not in (5.0, 20.0):
                    continue
                odd = np.arange(1, len(P), 2)  # the shapes stay point-symmetric: even degrees vanish
                a.semilogy(odd, np.array(P)[odd], ("-" if refine == 4 else "--"), color="C0" if t == "5" else "C3",
                           marker=".", label=f"refine {refine}, γ̇t = {t}")
            a.axvspan(L_WRINKLE, L_BAND_TOP, color="0.9", zorder=0)
            a.set_title(f"{shape}, {kind}", fontsize=9)
            a.set_xlabel("degree l")
            a.grid(alpha=0.3)
            a.legend(fontsize=7)
        axs[i, 0].set_ylabel("power per degree P_l (a²)")
    f.suptitle("Fig. 15 wrinkles: surface spectrum on two shell meshes (96³ fluid grid, G = 0.05, λ = 1)", fontsize=10)
    f.tight_layout()
    save_atomic(f, path)


if __name__ == "__main__":
    main()
