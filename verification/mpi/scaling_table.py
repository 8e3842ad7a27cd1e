"""Tables of the scaling runs (scaling.sh): median wall time of the time loop (the set-up apart) per
fluid solve and the split per phase over the whole run (largest over the ranks), speed-up and
efficiency. Writes scaling.csv and scaling.json."""
import csv
import json
import statistics
import sys
from pathlib import Path

out = Path(sys.argv[1])
PHASES = ["fluid_fft", "fluid_modes", "fluid_transpose", "fluid_gather", "shell", "spread_interp", "contact",
          "diagnostics", "io"]


def loop_seconds(label):
    """Wall time of the time loop: the time series' wall_seconds from the first output (t = 0,
    after the set-up) to the last."""
    with open(out / "runs" / label / "timeseries.csv") as f:
        rows = [r for r in csv.DictReader(f) if r.get("body", "0") == "0"]
    w = [float(r["wall_seconds"]) for r in rows]
    return max(w) - min(w)


def load(label):
    s = json.loads((out / "runs" / label / "summary.json").read_text())
    c = s["cost"]
    m = c.get("mpi", {}).get("max_over_ranks", {})  # (a serial run has no split of the slab solve)
    row = {"wall_s": loop_seconds(label), "setup_s": c["wall_seconds"] - loop_seconds(label), "solves": c["fluid_solves"]}
    row.update({p: m.get(p + "_s", float("nan")) for p in PHASES})
    row["markers"] = sum(b.get("markers", 0) for b in s.get("bodies", [])) if s.get("bodies") else None
    row["grid"] = s.get("grid_cells") or s.get("physics", {}).get("grid_cells")
    return row


runs = sorted((out / "runs").glob("*_r*"))
groups = {}
for d in runs:
    if not d.is_dir():
        continue
    case, rep = d.name.rsplit("_r", 1)
    groups.setdefault(case, []).append(load(d.name))
rows = []
for case, reps in sorted(groups.items()):
    name, P = case.rsplit("_np", 1)
    med = {k: statistics.median(r[k] for r in reps) for k in ["wall_s", "setup_s"] + PHASES}
    solves = reps[0]["solves"]
    row = {"case": name, "ranks": int(P), "repeats": len(reps), "wall_s": med["wall_s"], "setup_s": med["setup_s"],
           "wall_per_solve_ms": 1e3 * med["wall_s"] / solves}
    row.update({p + "_s": med[p] for p in PHASES})
    rows.append(row)
by = {(r["case"], r["ranks"]): r for r in rows}
for r in rows:
    one, ser = by.get((r["case"], 1)), by.get((r["case"], 0))
    weak = r["case"].startswith("weak")
    if one and r["ranks"] > 0:
        r["speedup"] = one["wall_s"] / r["wall_s"]
        r["efficiency"] = r["speedup"] if weak else r["speedup"] / r["ranks"]  # weak: T1 / TP
    if ser:
        r["speedup_vs_serial"] = ser["wall_s"] / r["wall_s"]
with open(out / "scaling.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=sorted({k for r in rows for k in r}, key=lambda k: list(rows[-1]).index(k) if k in rows[-1] else 99))
    w.writeheader()
    w.writerows(rows)
(out / "scaling.json").write_text(json.dumps({"rows": rows}, indent=2) + "\n")
hdr = ["case", "P", "setup s", "loop s", "ms/solve", "speed-up", "eff.", "vs serial"] + [p.replace("fluid_", "") for p in PHASES]
print(" ".join(f"{h:>11s}" for h in hdr))
for r in rows:
    vals = [r["case"], str(r["ranks"]), f"{r['setup_s']:.3f}", f"{r['wall_s']:.3f}", f"{r['wall_per_solve_ms']:.1f}",
            f"{r.get('speedup', float('nan')):.2f}", f"{r.get('efficiency', float('nan')):.2f}",
            f"{r.get('speedup_vs_serial', float('nan')):.2f}"]
    vals += [f"{r[p + '_s']:.3f}" for p in PHASES]
    print(" ".join(f"{v:>11s}" for v in vals))
