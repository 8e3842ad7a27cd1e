"""Per-solve cost model of an MPI run, fitted to the scaling runs (scaling.sh) and projected to
64-4096 ranks. Writes scaling_model.{csv,json,png} in OUT_DIR and prints the fit and the projection.

Model of one fluid solve on P ranks (grid nx x ny x nz, N cells; M markers in B bodies):
  fft        c_fft   * 6 N/P log2(nx ny)         plane FFTs of u, v, w (3 forward, 3 backward)
  modes      c_modes * N/P                        per-mode eliminations
  transpose  6 [c_copy S + (P-1) alpha + (P-1)/P S / beta],  S = 16 (nx/2+1) ny nz / P bytes per field
  ghosts     3 [2 alpha + 2 w nx ny 8 / beta],    w = 5 ghost planes
  reduce     2 [2 log2(P) alpha + 2 (P-1)/P 24 M / beta]  (marker forces and velocities summed)
  shell      c_shell M / min(P, B)                each body's force on one rank
  spread     c_rep M + c_par M / P                stencils of every marker on every rank (replicated),
                                                  spreading onto own planes and interpolation of own markers
  other      c_diag M                              diagnostics, contact search, output (replicated)
  rest       c_restM M + c_restN N / P              the wall time outside the timed phases (the time
                                                  integrator's vector work on every rank, the stencils'
                                                  set-up), fitted to the 1-rank sphere and suspension
The compute constants come from the 1-rank runs; alpha, beta (this machine's shared memory) from the
2-rank runs. The projection replaces alpha, beta by a cluster's (stated below)."""
import csv
import json
import math
import sys
from pathlib import Path

out = Path(sys.argv[1])
rows = json.loads((out / "scaling.json").read_text())["rows"]
SOLVES = 20


def case_size(case):
    if case == "sphere_128":
        return dict(nx=128, ny=128, nz=128, M=2562, B=1)
    if case == "suspension_128":
        return dict(nx=128, ny=128, nz=128, M=24 * 2562, B=24)
    raise KeyError(case)


def per_solve(r, k):
    return r[k + "_s"] / SOLVES


def terms(sz, P, c, alpha, beta):
    nx, ny, nz, M, B = sz["nx"], sz["ny"], sz["nz"], sz["M"], sz["B"]
    N = nx * ny * nz
    S = 16 * (nx // 2 + 1) * ny * nz / P
    t = {
        "fft": c["fft"] * 6 * N / P * math.log2(nx * ny),
        "modes": c["modes"] * N / P,
        "transpose": 6 * (c["copy"] * S + (P - 1) * alpha + (P - 1) / P * S / beta),
        "ghosts": 0.0 if P == 1 else 3 * (2 * alpha + 2 * 5 * nx * ny * 8 / beta),
        "reduce": 0.0 if P == 1 else 2 * (2 * math.log2(P) * alpha + 2 * (P - 1) / P * 24 * M / beta),
        "shell": c["shell"] * M / min(P, B),
        "spread": c["rep"] * M + c["par"] * M / P,
        "other": c["diag"] * M,
        "rest": c["restM"] * M + c["restN"] * N / P,
    }
    t["total"] = sum(t.values())
    return t


by = {(r["case"], r["ranks"]): r for r in rows}
s1, s2 = by[("suspension_128", 1)], by.get(("suspension_128", 2))
sz = case_size("suspension_128")
N = sz["nx"] * sz["ny"] * sz["nz"]
S1 = 16 * (sz["nx"] // 2 + 1) * sz["ny"] * sz["nz"]
c = {
    "fft": per_solve(s1, "fluid_fft") / (6 * N * math.log2(sz["nx"] * sz["ny"])),
    "modes": per_solve(s1, "fluid_modes") / N,
    "copy": per_solve(s1, "fluid_transpose") / (6 * S1),
    "shell": per_solve(s1, "shell") / sz["M"],
    "diag": (per_solve(s1, "diagnostics") + per_solve(s1, "contact") + per_solve(s1, "io")) / sz["M"],
}
# spreading: replicated and parallel parts from the 1- and 2-rank runs
sp1 = per_solve(s1, "spread_interp")
sp2 = per_solve(s2, "spread_interp") if s2 else sp1
c["par"] = max(0.0, 2 * (sp1 - sp2)) / sz["M"]
c["rep"] = max(0.0, sp1 / sz["M"] - c["par"])
# the rest: wall minus the timed phases, per solve, on 1 rank: sphere (few markers) and suspension
TIMED = ["fluid_fft", "fluid_modes", "fluid_transpose", "fluid_gather", "shell", "spread_interp", "contact",
         "diagnostics", "io"]


def rest(r):  # (the phases' totals hold the set-up's share too; the loop's wall does not)
    return max(0.0, r["wall_s"] - sum(r[k + "_s"] for k in TIMED)) / SOLVES


o1 = by[("sphere_128", 1)]
Ms, Mb = 2562, sz["M"]
c["restM"] = max(0.0, (rest(s1) - rest(o1)) / (Mb - Ms))
c["restN"] = max(0.0, rest(o1) - c["restM"] * Ms) / N
# shared memory: alpha from the ghosts' exchange (small messages), beta from the transposes
alpha, beta = 1e-6, 5e9
if s2:
    tr2 = per_solve(s2, "fluid_transpose") - 6 * c["copy"] * S1 / 2
    beta = max(1e8, 6 * 0.5 * (S1 / 2) / max(tr2 - 6 * alpha, 1e-9))
fit = []
for (case, P), r in sorted(by.items()):
    if case.startswith("weak") or P == 0:  # (P = 0: the serial program)
        continue
    t = terms(case_size(case), P, c, alpha, beta)
    fit.append({"case": case, "ranks": P, "measured_ms": 1e3 * r["wall_s"] / SOLVES, "model_ms": 1e3 * t["total"]})

# The projection: a suspension of 2048 capsules (2562 nodes each) on 512^3, on a cluster
# (assumptions: alpha = 2 us per message, 12.5 GB/s per node shared by 32 ranks of a node in an
# all-to-all, compute constants of this machine's cores).
CL_ALPHA, CL_NODE_BW, CL_RPN = 2e-6, 12.5e9, 32
def project(big):
    rows = []
    for P in [1, 4, 16, 64, 128, 256, 512, 1024, 2048, 4096]:
        beta_p = CL_NODE_BW / min(P, CL_RPN) if P > 1 else 1e12
        t = terms(big, P, c, CL_ALPHA, beta_p)
        slab_ok = big["nz"] >= 2 * P
        # pencils (P = q x q over y and z): two transposes over q = sqrt(P) ranks each, twice the volume
        q = math.sqrt(P)
        Sb = 16 * (big["nx"] // 2 + 1) * big["ny"] * big["nz"] / P  # bytes of one field's spectrum per rank
        pen = dict(t)
        pen["transpose"] = 6 * (2 * c["copy"] * Sb + 2 * (q - 1) * CL_ALPHA + 2 * (q - 1) / q * Sb / beta_p)
        pen["total"] = sum(v for k, v in pen.items() if k != "total")
        rows.append({"ranks": P, "slabs_possible": slab_ok, **{f"{k}_ms": 1e3 * v for k, v in t.items()},
                     "pencil_transpose_ms": 1e3 * pen["transpose"], "pencil_total_ms": 1e3 * pen["total"]})
    return rows


big = dict(nx=512, ny=512, nz=512, M=2048 * 2562, B=2048)
one = dict(nx=512, ny=512, nz=512, M=10242, B=1)
proj = project(big)
proj_one = project(one)


def crossover(rows):  # the first rank count where the transposes cost more than the FFTs and mode solves
    for r in rows:
        if r["ranks"] > 1 and r["transpose_ms"] > r["fft_ms"] + r["modes_ms"]:
            return r["ranks"]
    return None


res = {"constants": c, "alpha_shared_s": alpha, "beta_shared_Bps": beta, "fit": fit,
       "cluster": {"alpha_s": CL_ALPHA, "node_bandwidth_Bps": CL_NODE_BW, "ranks_per_node": CL_RPN},
       "projection_case": "512^3, 2048 capsules x 2562 nodes", "projection": proj,
       "projection_one_capsule": proj_one, "transposes_dominate_from_ranks": crossover(proj_one)}
(out / "scaling_model.json").write_text(json.dumps(res, indent=2) + "\n")
with open(out / "scaling_model.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=["case"] + list(proj[0]))
    w.writeheader()
    w.writerows([{"case": "suspension", **r} for r in proj] + [{"case": "one_capsule", **r} for r in proj_one])
print("fit (ms per fluid solve, measured vs model):")
for x in fit:
    print(f"  {x['case']:16s} P={x['ranks']}  {x['measured_ms']:8.1f}  {x['model_ms']:8.1f}")
print(f"shared memory: beta = {beta / 1e9:.2f} GB/s (fitted), alpha = {alpha * 1e6:.1f} us (assumed)")
keys = ["fft", "modes", "transpose", "ghosts", "reduce", "shell", "spread", "other", "rest", "total"]
for title, rows in [("512^3 with 2048 capsules (2562 nodes each)", proj), ("512^3 with one capsule (10242 nodes)", proj_one)]:
    print(f"projection, {title}, ms per fluid solve (cluster: alpha {CL_ALPHA * 1e6:g} us, "
          f"{CL_NODE_BW / 1e9:g} GB/s per node, {CL_RPN} ranks per node):")
    print(f"{'P':>6s} {'slabs':>6s} " + " ".join(f"{k:>9s}" for k in keys) + f" {'pencil tr':>9s} {'pencil tot':>10s}")
    for p in rows:
        print(f"{p['ranks']:6d} {str(p['slabs_possible']):>6s} " + " ".join(f"{p[k + '_ms']:9.1f}" for k in keys)
              + f" {p['pencil_transpose_ms']:9.1f} {p['pencil_total_ms']:10.1f}")
print(f"one capsule: the transposes cost more than the FFTs and mode solves from P = {crossover(proj_one)}")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    P = [p["ranks"] for p in proj[1:]]
    for k in ["fft", "transpose", "reduce", "spread", "other", "total"]:
        ax.loglog(P, [p[k + "_ms"] for p in proj[1:]], marker="o", label=k)
    ax.loglog(P, [p["pencil_total_ms"] for p in proj[1:]], "k--", label="total, pencils")
    ax.loglog(P, [p["total_ms"] for p in proj_one[1:]], "k:", marker="s", label="total, one capsule")
    ax.set_xlabel("ranks")
    ax.set_ylabel("ms per fluid solve (model)")
    ax.set_title("512^3, 2048 capsules: projected cost per solve")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "scaling_model.png.tmp.png", dpi=120)
    Path(out / "scaling_model.png.tmp.png").replace(out / "scaling_model.png")
except ImportError:
    pass
