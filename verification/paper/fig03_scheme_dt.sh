#!/usr/bin/env bash
# Fig. 3's transient lag of the paper's scheme at Re = 0.01 against its step: the sphere (G = 0.1) on
# 32^3 / 642 to t = 4 by the fast path (adaptive), by the steady Stokes solve, and by the paper's
# scheme (projection/ADI, AB2, implicit midpoint by JFNK) at dt = 0.02, 0.01, 0.005; prints D at
# t = 1, 2, 4 and the difference to the fast path. The lag is grid-independent (64^3 and 96^3 alike),
# so the coarse grid shows it at a small cost (~30 s in all).
#   bash verification/paper/fig03_scheme_dt.sh [OUT]      (OUT: out/verification/paper-scheme-dt)
set -euo pipefail
cd "$(dirname "$0")/../.."
CF=${CF:-build/apps/capsflow}
OUT=${1:-${VERIFICATION_OUT:-out/verification}/paper-scheme-dt}
S=verification/paper/scenes/sphere_nh.toml
mkdir -p "$OUT"
base=(--set flow.n=32 --set capsule.refine=2 --set time.t_end=4 --set shell.G=0.1)
paper=(--set flow.Re=0.01 --set flow.scheme='"paper"' --set time.integrator='"jfnk"' --set time.adaptive=false)
run() { local n=$1; shift; [ -f "$OUT/$n/summary.json" ] || "$CF" shear "$S" "${base[@]}" "$@" --out "$OUT/$n" -q --no-plot --overwrite > "$OUT/$n.log" 2>&1; }
run stokes --set flow.Re=0
run fast --set flow.Re=0.01
for dt in 0.02 0.01 0.005; do run paper_dt$dt "${paper[@]}" --set time.dt=$dt; done
/usr/bin/python3 - "$OUT" <<'PY'
import csv, json, os, sys
out = sys.argv[1]
def D(name):
    rows = list(csv.DictReader(open(os.path.join(out, name, "timeseries.csv"))))
    return {t: float(next(r["D_xz"] for r in rows if abs(float(r["t"]) - t) < 1e-9)) for t in (1.0, 2.0, 4.0)}
fast = D("fast")
res = {}
print("| run | D(1) | D(2) | D(4) | D(4) − fast | wall (s) |")
print("|---|---|---|---|---|---|")
for n in ("stokes", "fast", "paper_dt0.02", "paper_dt0.01", "paper_dt0.005"):
    d = D(n)
    w = json.load(open(os.path.join(out, n, "summary.json")))["cost"]["wall_seconds"]
    res[n] = {"D": d, "wall_s": w}
    print(f"| {n} | {d[1.0]:.5f} | {d[2.0]:.5f} | {d[4.0]:.5f} | {d[4.0] - fast[4.0]:+.5f} | {w:.1f} |")
json.dump(res, open(os.path.join(out, "scheme_dt.json"), "w"), indent=1)
PY
