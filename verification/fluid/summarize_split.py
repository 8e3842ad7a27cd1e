#!/usr/bin/python3
"""Summarise split_before_after.sh: medians of the wall time and of each phase per version and
thread count, speed-ups; writes PREFIX.json (every run and the medians), PREFIX.txt (the table)
and PREFIX.png (stacked bars). Usage: /usr/bin/python3 summarize_split.py PREFIX"""
import glob
import json
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "plots"))
from plot_common import save_atomic  # noqa: E402

prefix = sys.argv[1]
phases = ["fluid", "spread_interp", "shell", "diagnostics", "io", "other"]
runs = {}
for v in ("before", "after"):
    for f in sorted(glob.glob(f"{prefix}_{v}_*.json")):
        for row in json.load(open(f))["split"]:
            runs.setdefault(f"{v}/{row['threads']}", []).append(row)
med = {}
for k, rows in runs.items():
    med[k] = {c: statistics.median(r[c + "_s"] for r in rows) for c in ["wall"] + phases}
    med[k].update(repeats=len(rows), steps=rows[0]["steps"], fluid_solves=rows[0]["fluid_solves"],
                  final_D=rows[0]["final_D"], walls=[r["wall_s"] for r in rows])
lines = [f"{os.path.basename(prefix)}: medians of {len(next(iter(runs.values())))} interleaved repeats [s]",
         f"{'version':8}{'threads':>8}{'wall':>9}" + "".join(f"{p:>14}" for p in phases) + f"{'steps':>7}{'solves':>8}  final D"]
for k in sorted(med, key=lambda k: (k.split('/')[0] != "before", int(k.split('/')[1]))):
    m = med[k]
    v, t = k.split("/")
    lines.append(f"{v:8}{t:>8}{m['wall']:9.2f}" + "".join(f"{m[p]:14.2f}" for p in phases) +
                 f"{m['steps']:7d}{m['fluid_solves']:8d}  {m['final_D']:.12f}")
ratios = {}
for v in ("before", "after"):
    if f"{v}/1" in med and f"{v}/2" in med:
        ratios[f"{v}: 2 threads / 1 thread"] = med[f"{v}/1"]["wall"] / med[f"{v}/2"]["wall"]
for t in ("1", "2"):
    if f"before/{t}" in med and f"after/{t}" in med:
        ratios[f"after / before, {t} thread(s)"] = med[f"before/{t}"]["wall"] / med[f"after/{t}"]["wall"]
        ratios[f"after / before, {t} thread(s), fluid"] = med[f"before/{t}"]["fluid"] / med[f"after/{t}"]["fluid"]
for k, r in ratios.items():
    lines.append(f"speed-up {k}: {r:.2f}")
log = prefix + ".log"
if os.path.exists(log):
    lines.append("load averages during the runs:")
    lines += ["  " + l.rstrip() for l in open(log)]
open(prefix + ".txt", "w").write("\n".join(lines) + "\n")
json.dump({"runs": runs, "medians": med, "speedups": ratios}, open(prefix + ".json", "w"), indent=1)
print("\n".join(lines))

fig, ax = plt.subplots(figsize=(7, 4))
keys = sorted(med, key=lambda k: (k.split('/')[0] != "before", int(k.split('/')[1])))
bottom = [0.0] * len(keys)
for p in phases:
    vals = [max(med[k][p], 0.0) for k in keys]
    ax.bar(range(len(keys)), vals, bottom=bottom, label=p)
    bottom = [b + v for b, v in zip(bottom, vals)]
ax.set_xticks(range(len(keys)))
ax.set_xticklabels([k.replace("/", ", ") + " thr" for k in keys])
ax.set_ylabel("wall time [s] (median)")
ax.set_title(os.path.basename(prefix))
ax.legend(fontsize=8)
fig.tight_layout()
save_atomic(fig, prefix + ".png")
