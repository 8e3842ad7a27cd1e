#!/usr/bin/env python3
"""Late-time values of the reference D(t) curves in this directory (the numbers quoted in README.md).

For every curve: last time, last D, mean and spread (max - min) of D over the last time unit.
For Huet's runs also the inclination of the farthest node, folded into (-90, 90] degrees.
Run: python3 verification/reference/summarise.py
"""
import csv
import glob
import math
import os
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def late(ts, ds):
    t_end = ts[-1]
    sel = [d for t, d in zip(ts, ds) if t >= t_end - 1.0]
    return t_end, ds[-1], sum(sel) / len(sel), max(sel) - min(sel), len(sel)


def fold_deg(theta):  # farthest-node angle: the two tips differ by pi
    deg = math.degrees(theta) % 180.0
    return deg - 180.0 if deg > 90.0 else deg


def main():
    print(f"{'file':52s} {'series':10s} {'G':>7s} {'t_end':>6s} {'D_last':>7s} {'D_mean1':>7s} {'spread':>7s} {'n':>4s} {'theta_deg':>9s}")
    for path in sorted(glob.glob(os.path.join(HERE, "*_D_t.csv"))):
        curves = defaultdict(list)
        for r in rows(path):
            curves[(r.get("series", "-"), r["G"])].append(r)
        for (series, g), rs in sorted(curves.items(), key=lambda kv: (kv[0][0], float(kv[0][1]))):
            rs.sort(key=lambda r: float(r["t"]))
            ts = [float(r["t"]) for r in rs]
            ds = [float(r["D"]) for r in rs]
            t_end, d_last, d_mean, spread, n = late(ts, ds)
            th = ""
            if "theta" in rs[0]:
                sel = [fold_deg(float(r["theta"])) for r in rs if float(r["t"]) >= t_end - 1.0]
                th = f"{sum(sel) / len(sel):9.2f}"
            print(f"{os.path.basename(path):52s} {series:10s} {g:>7s} {t_end:6.2f} {d_last:7.4f} {d_mean:7.4f} {spread:7.4f} {n:4d} {th}")


if __name__ == "__main__":
    main()
