#!/usr/bin/python3
"""`capsflow stretch`: impossible values are refused with the option's name and exit code 2 before any
work; a run on the coarse disc prints one JSON object with one entry per load in "forces_pN",
"axial_um", "transverse_um", the parameters and the wall time, and --out writes the CSV, JSON and VTK.
    check_cmd_stretch.py CAPSFLOW SCRATCH_DIR"""
import csv
import json
import os
import shutil
import subprocess
import sys

exe, scratch = sys.argv[1], sys.argv[2]
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
small = ["--refine", "2", "--steps", "2", "--force-max-pN", "20"]


def run(args):
    return subprocess.run([exe, "stretch", *small, *args], capture_output=True, text=True)


refused = [
    (["--radius-um", "0"], "--radius-um"),
    (["--Gs-uN-per-m", "-5"], "--Gs-uN-per-m"),
    (["--Gs-uN-per-m", "nan"], "--Gs-uN-per-m"),
    (["--C", "-1"], "--C"),
    (["--kappa-J", "inf"], "--kappa-J"),
    (["--kappa-J", "1e-15"], "--kappa-J"),  # h >= R0 / 2: not a thin shell
    (["--force-max-pN", "-1"], "--force-max-pN"),
    (["--steps", "0"], "--steps"),
    (["--patch-um", "0"], "--patch-um"),
    (["--patch-um", "9"], "--patch-um"),
    (["--element", "q9"], "--element"),
    (["--law", "yeoh"], "--law"),
    (["--bending", "hinge"], "--bending"),
    (["--bending", "direct", "--element", "p2"], "--bending"),  # direct bending needs the C1 element
    (["--bending", "direct", "--bending-poisson", "1.5"], "--bending-poisson"),
]
for i, (args, name) in enumerate(refused):
    out = os.path.join(scratch, f"refused_{i}")
    p = run([*args, "--out", out])
    assert p.returncode == 2, (args, p.returncode, p.stderr)
    assert name in p.stderr, (args, p.stderr)
    assert not os.path.exists(out), (args, "wrote output")

out = os.path.join(scratch, "run")
p = run(["--json", "--out", out])
assert p.returncode == 0, p.stderr
j = json.loads(p.stdout)
for key in ("forces_pN", "axial_um", "transverse_um"):
    assert isinstance(j[key], list) and len(j[key]) == 3, (key, j.get(key))
assert j["forces_pN"] == [0, 10, 20], j["forces_pN"]
assert abs(j["axial_um"][0] - 7.82) < 1e-9 and abs(j["transverse_um"][0] - 7.82) < 1e-9, j["axial_um"][0]
assert j["axial_um"][2] > j["axial_um"][1] > j["axial_um"][0], j["axial_um"]
assert j["transverse_um"][2] < j["transverse_um"][0], j["transverse_um"]
assert j["parameters"]["Gs_uN_per_m"] == 5.3 and j["parameters"]["radius_um"] == 3.91, j["parameters"]
assert j["wall_seconds"] > 0 and j["converged"] is True
saved = json.load(open(os.path.join(out, "stretch.json")))
assert saved["axial_um"] == j["axial_um"], "stretch.json differs from stdout"
rows = list(csv.DictReader(open(os.path.join(out, "stretch.csv"))))
assert [float(r["force_pN"]) for r in rows] == j["forces_pN"], rows
assert os.path.getsize(os.path.join(out, "stretch_final.vtu")) > 0
assert j["parameters"]["bending"] == "thickness" and j["parameters"]["bending_poisson"] is None, j["parameters"]
# direct bending: no thickness, no thin-shell limit on kappa (1e-15 J is a thickness of 0.5 R0 and more)
d = json.loads(run(["--json", "--bending", "direct"]).stdout)
assert d["parameters"]["bending"] == "direct" and d["parameters"]["bending_poisson"] == 0.5, d["parameters"]
assert d["parameters"]["thickness_over_R0"] is None and d["converged"] is True, d["parameters"]
assert d["axial_um"][0] == j["axial_um"][0] and d["axial_um"][2] != j["axial_um"][2], (d["axial_um"], j["axial_um"])
stiff = run(["--json", "--bending", "direct", "--kappa-J", "1e-15"])
assert stiff.returncode == 0, stiff.stderr
assert json.loads(stiff.stdout)["axial_um"][2] < d["axial_um"][2], "a larger kappa must stretch the cell less"
m = json.loads(run(["--json", "--bending", "direct", "--membrane"]).stdout)
assert m["parameters"]["bending"] == "none" and m["axial_um"][2] > d["axial_um"][2], (m["parameters"], m["axial_um"])
p = run([])
assert p.returncode == 0 and "axial [um]" in p.stdout, p.stdout
p = run(["--bending", "direct"])
assert p.returncode == 0 and "direct bending, nu_b = 0.5" in p.stdout, p.stdout
print(f"check_cmd_stretch: OK ({len(refused)} refused values, JSON keys, CSV, VTK, table, direct bending)")
