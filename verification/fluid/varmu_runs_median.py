#!/usr/bin/env python3
"""Median over repeated `capsflow bench fluid --scheme stokes-varmu` runs, per scheme and N.

Usage: varmu_runs_median.py DIR [DIR ...]   (each DIR holds a bench_fluid.csv of one run)
Prints, per (scheme, N): the runs' median of time_ms, ratio_uniform, ratio_window, of one window
solve / one full solve (ratio_uniform / ratio_window, windowed rows), the iterations/solves
(identical across runs), and the per-run ratio_uniform values. On a shared
machine one run's ratio swings with the load; the median of a few runs is the number to quote.
"""
import csv
import statistics
import sys
from pathlib import Path


def main(dirs):
    rows = {}
    for d in dirs:
        with open(Path(d) / "bench_fluid.csv") as f:
            for r in csv.DictReader(f):
                rows.setdefault((r["scheme"], int(r["n"])), []).append(r)
    print(f"{'scheme':18s} {'N':>4s} {'time_ms':>9s} {'/uniform':>9s} {'/window':>8s} {'win/uni':>8s} {'its':>4s} {'solves':>6s}  runs' /uniform")
    for (scheme, n), rs in sorted(rows.items(), key=lambda x: (x[0][0], x[0][1])):
        med = lambda k: statistics.median(float(r[k]) for r in rs)
        its = sorted({r["iterations"] for r in rs})
        print(f"{scheme:18s} {n:4d} {med('time_ms'):9.1f} {med('ratio_uniform'):9.2f} {med('ratio_window'):8.2f} "
              f"{statistics.median(float(r['ratio_uniform']) / float(r['ratio_window']) if float(r['ratio_window']) > 0 else 0.0 for r in rs):8.3f} "
              f"{'/'.join(its):>4s} {rs[0]['uniform_solves']:>6s}  " + " ".join(f"{float(r['ratio_uniform']):.2f}" for r in rs))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
