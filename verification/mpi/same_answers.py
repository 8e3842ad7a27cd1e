"""Compares the summaries written by same_answers.sh; writes same_answers.{csv,json}."""
import csv
import json
import sys
from pathlib import Path

out = Path(sys.argv[1])


def finals(name):
    s = json.loads((out / name / "summary.json").read_text())
    bodies = s.get("bodies") or [{"final": s["final"]}]
    return [b["final"] for b in bodies], s


def numbers(final):
    flat = {}
    for k, v in final.items():
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            flat[k] = float(v)
        elif isinstance(v, list) and all(isinstance(x, (int, float)) for x in v):
            for i, x in enumerate(v):
                flat[f"{k}[{i}]"] = float(x)
    return flat


def difference(a, b):
    fa, sa = finals(a)
    fb, sb = finals(b)
    d = 0.0
    for x, y in zip(fa, fb):
        nx, ny = numbers(x), numbers(y)
        d = max([d] + [abs(nx[k] - ny[k]) for k in nx if k in ny])
    return d, fa[0]["D_xz"], fb[0]["D_xz"], sa.get("status"), sb.get("status")


# (run, reference, what, tolerance: 0 = bitwise)
cases = [
    ("sphere_np1", "sphere_serial_nowindow", "sphere, 1 rank vs serial whole-box solve", 0.0),
    ("sphere_np2", "sphere_serial_nowindow", "sphere, 2 ranks vs serial whole-box solve", 0.0),
    ("sphere_np2", "sphere_np1", "sphere, 2 ranks vs 1 rank", 0.0),
    ("sphere_np2", "sphere_serial", "sphere, 2 ranks vs serial default (window solve)", 1e-10),
    ("sphere_np3", "sphere_serial_nowindow", "sphere, 3 ranks (11, 11, 10 planes) vs serial whole-box", 0.0),
    ("two_np2", "two_serial_nowindow", "two capsules, 2 ranks vs serial whole-box", 0.0),
    ("two_np3", "two_serial_nowindow", "two capsules, 3 ranks vs serial whole-box", 0.0),
    ("channel_np2", "channel_serial_nowindow", "channel (Poiseuille), 2 ranks vs serial whole-box", 0.0),
    ("rkc_np2", "rkc_serial_nowindow", "integrator rkc (t = 1), 2 ranks vs serial whole-box", 0.0),
    ("jfnk_np2", "jfnk_serial_nowindow", "integrator jfnk (implicit), 2 ranks vs serial whole-box", 0.0),
    ("c1_np2", "c1_serial_nowindow", "subdivision element, 2 ranks vs serial whole-box", 0.0),
    ("l5_np2", "l5_serial_nowindow", "lambda = 5, 2 ranks vs serial whole-box", 0.0),
    ("l5_np2", "l5_serial", "lambda = 5, 2 ranks vs serial default (window solve)", 1e-10),
    ("re_np2", "re_serial", "Re = 0.05 (fast scheme), 2 ranks vs serial", 0.0),
    ("re_restart_np2_np1", "re_restart_np2_np2", "Re = 0.05, stopped on 2 ranks, resumed on 1 vs on 2", 0.0),
    ("re_restart_np2_serial", "re_restart_np2_np2", "Re = 0.05, stopped on 2 ranks, resumed serially", 0.0),
    ("int_np2_np1", "sphere_np2", "interrupted on 2 ranks, resumed on 1, vs uninterrupted", 0.0),
    ("int_np2_np3", "sphere_np2", "interrupted on 2 ranks, resumed on 3, vs uninterrupted", 0.0),
    ("int_np2_serial", "sphere_serial", "interrupted on 2 ranks, resumed serially, vs serial", 1e-10),
    ("re_int_np2_np1", "re_np2", "Re = 0.05, interrupted on 2, resumed on 1, vs uninterrupted", 0.0),
    ("restart_np2_np1", "restart_np2_np2", "stopped on 2 ranks at t = 1, resumed on 1 rank vs on 2", 0.0),
    ("restart_serial_serial", "restart_np2_np2", "the same stop and resume, serial whole-box vs 2 ranks", 0.0),
    ("restart_np2_serial", "restart_np2_np2", "stopped on 2 ranks, resumed serially (window solve)", 1e-10),
]
def h5_difference(a, b):
    """Largest difference over every dataset of the two runs' run.h5 (None if a dataset is missing)."""
    import h5py
    import numpy as np

    def walk(group, acc, path=""):
        for k in group:
            o = group[k]
            if isinstance(o, h5py.Dataset):
                acc[path + "/" + k] = o[()]
            else:
                walk(o, acc, path + "/" + k)
        return acc

    with h5py.File(out / a / "run.h5", "r") as fa, h5py.File(out / b / "run.h5", "r") as fb:
        A, B = walk(fa, {}), walk(fb, {})
    if set(A) != set(B):
        return None
    return max(float(np.max(np.abs(A[k] - B[k]))) if A[k].size else 0.0 for k in A)


rows, ok = [], True
print(f"{'comparison':58s} {'D_xz':>20s} {'max |diff| final':>17s} {'allowed':>8s}  verdict")
for run, ref, what, tol in cases:
    d, Da, Db, st_a, st_b = difference(run, ref)
    good = d <= tol and st_a == "completed" and st_b == "completed"
    ok = ok and good
    rows.append({"comparison": what, "run": run, "reference": ref, "D_xz": Da, "D_xz_reference": Db,
                 "max_abs_diff": d, "allowed": tol, "pass": good})
    print(f"{what:58s} {Da:20.16f} {d:17.3e} {tol:8.0e}  {'ok' if good else 'FAILED'}")
d = h5_difference("h5_np2", "h5_serial_nowindow")
good = d is not None and d == 0.0
ok = ok and good
rows.append({"comparison": "run.h5 (surfaces and flow fields), 2 ranks vs serial whole-box", "run": "h5_np2",
             "reference": "h5_serial_nowindow", "D_xz": None, "D_xz_reference": None, "max_abs_diff": d,
             "allowed": 0.0, "pass": good})
print(f"{rows[-1]['comparison']:58s} {'':20s} {d if d is not None else float('nan'):17.3e} {0.0:8.0e}  {'ok' if good else 'FAILED'}")
with open(out / "same_answers.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
(out / "same_answers.json").write_text(json.dumps({"cases": rows, "pass": ok}, indent=2) + "\n")
sys.exit(0 if ok else 1)
