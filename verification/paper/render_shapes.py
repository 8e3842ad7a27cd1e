#!/usr/bin/env python3
"""Render capsule shapes from a run's VTK snapshots (matplotlib 3-D, no display needed).

Each 6-node triangle is drawn as its four vertex/mid-edge sub-triangles, coloured by the smaller
principal tension over Gs (cell field tension_min_over_Gs: blue = compression, the cause of the
buckling wrinkles of Fig. 15) with --tension, plain otherwise, and shaded by a fixed light. The shear plane is x-z (flow along x,
walls z = ±5a), the vorticity axis y.

    render_shapes.py OUT.png [--cols N] [--title T] [--tension] [--view E,A] RUNDIR@TIME=LABEL ...   # chosen snapshots
    render_shapes.py OUT.png --sequence RUNDIR [--frames 8] [--title T]     # over one tumbling flip

The snapshot used for TIME is the one of the run's capsule.pvd nearest to TIME.
"""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import cm, colors  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "plots"))
import paperlib as pl  # noqa: E402
from plot_common import save_atomic  # noqa: E402

SUB = [(0, 3, 5), (3, 1, 4), (5, 4, 2), (3, 4, 5)]  # sub-triangles of a 6-node triangle (3=01, 4=12, 5=20)
TMIN, TMAX = -0.3, 0.3  # colour range of the tension (units of Gs)


def snapshots(run_dir):
    """(time, file) of every snapshot of the run's capsule.pvd."""
    root = ET.parse(os.path.join(run_dir, "capsule.pvd")).getroot()
    return [(float(d.get("timestep")), os.path.join(run_dir, d.get("file"))) for d in root.iter("DataSet")]


def nearest(run_dir, t):
    snaps = snapshots(run_dir)
    if not snaps:
        raise SystemExit(f"render_shapes: no snapshots in {run_dir} (run with time.vtk_every > 0)")
    return min(snaps, key=lambda s: abs(s[0] - t))


def read(path):
    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    x = vtk_to_numpy(g.GetPoints().GetData())
    conn = vtk_to_numpy(g.GetCells().GetConnectivityArray()).reshape(-1, 6)
    tmin = g.GetCellData().GetArray("tension_min_over_Gs")
    tmin = vtk_to_numpy(tmin) if tmin is not None else np.zeros(len(conn))
    return x, conn, tmin


def draw(ax, path, label, view, field=True):
    x, conn, tmin = read(path)
    x = x - x.mean(axis=0)
    tris = np.array([[conn[e, a], conn[e, b], conn[e, c]] for e in range(len(conn)) for a, b, c in SUB])
    val = np.repeat(tmin, 4)
    P = x[tris]
    n = np.cross(P[:, 1] - P[:, 0], P[:, 2] - P[:, 0])
    n /= np.linalg.norm(n, axis=1)[:, None] + 1e-300
    light = np.array([0.3, -0.8, 0.6])
    light /= np.linalg.norm(light)
    shade = 0.45 + 0.55 * np.abs(n @ light)
    if field:
        rgba = cm.coolwarm(colors.Normalize(TMIN, TMAX)(np.clip(val, TMIN, TMAX)))  # blue: compression
    else:
        rgba = np.tile([0.85, 0.72, 0.62, 1.0], (len(P), 1))
    rgba[:, :3] *= shade[:, None]
    ax.add_collection3d(Poly3DCollection(P, facecolors=rgba, edgecolors="none"))
    L = 1.6
    ax.set_xlim(-L, L)
    ax.set_ylim(-L, L)
    ax.set_zlim(-L, L)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(*view)
    ax.set_xlabel("x (flow)", fontsize=7, labelpad=-8)
    ax.set_ylabel("y", fontsize=7, labelpad=-8)
    ax.set_zlabel("z", fontsize=7, labelpad=-8)
    ax.tick_params(labelsize=5, pad=-3)
    ax.set_title(label, fontsize=8)
    return float(tmin.min())


def figure(panels, out, cols, title, view, field):
    rows = math.ceil(len(panels) / cols)
    f = plt.figure(figsize=(3.3 * cols + (1.2 if field else 0), 3.3 * rows + 0.4))
    for i, (path, label) in enumerate(panels):
        ax = f.add_subplot(rows, cols, i + 1, projection="3d")
        draw(ax, path, label, view, field)
    f.subplots_adjust(left=0.0, right=0.86 if field else 1.0, bottom=0.02, top=0.9, wspace=0.0, hspace=0.1)
    if field:
        sm = cm.ScalarMappable(norm=colors.Normalize(TMIN, TMAX), cmap=cm.coolwarm)
        f.colorbar(sm, cax=f.add_axes([0.89, 0.25, 0.015, 0.5]), label="smaller principal tension / Gs (blue: compression)")
    if title:
        f.suptitle(title, fontsize=10)
    save_atomic(f, out, dpi=110)
    plt.close(f)
    print("render_shapes:", out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("items", nargs="*", help="RUNDIR@TIME=LABEL")
    ap.add_argument("--cols", type=int, default=4)
    ap.add_argument("--title", default="")
    ap.add_argument("--sequence", help="a run directory: frames over its first tumbling flip")
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--tension", action="store_true", help="colour by the smaller principal tension")
    ap.add_argument("--view", default="20,-110", help="elevation,azimuth in degrees (-90 = looking along +y)")
    a = ap.parse_intermixed_args()
    panels = []
    if a.sequence:
        run = pl.Run(a.sequence)
        fl = pl.flips(run.t, run.theta, 0.0)
        if len(fl) >= 2:  # half a flip period either side of the first flip
            P = fl[1] - fl[0]
            t0, t1 = fl[0] - 0.5 * P, fl[0] + 0.5 * P
        elif fl:
            t0, t1 = max(0.0, fl[0] - 5), min(run.t_end, fl[0] + 5)
        else:
            t0, t1 = 0.0, run.t_end
        seen = set()
        for t in np.linspace(t0, t1, a.frames):
            ts, path = nearest(a.sequence, t)
            if path in seen:
                continue
            seen.add(path)
            th = float(np.interp(ts, run.t, run.theta)) / math.pi
            panels.append((path, f"γ̇t = {ts:.0f}, θ/π = {th:+.2f}"))
    for it in a.items:
        d, rest = it.split("@", 1)
        t, label = rest.split("=", 1) if "=" in rest else (rest, "")
        ts, path = nearest(d, float(t))
        panels.append((path, label or f"γ̇t = {ts:g}"))
    if not panels:
        raise SystemExit("render_shapes: nothing to render")
    figure(panels, a.out, min(a.cols, len(panels)), a.title, tuple(float(v) for v in a.view.split(",")), a.tension)


if __name__ == "__main__":
    main()
