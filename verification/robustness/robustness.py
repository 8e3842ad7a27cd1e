#!/usr/bin/env python3
"""Robustness of the capsflow program (issue 12): every case runs the real program as a user would
and is judged by its exit code, the first line of stderr and, where it matters, what the run
directory says (summary.json, timeseries.csv, checkpoint.bin).

Prints the table (case, exit code, first line of stderr, verdict) and writes robustness.{csv,json,png}
to --results (default out/verification/robustness, or $VERIFICATION_OUT/robustness). Exit code 0
when every verdict is good.

  robustness.py --capsflow build/apps/capsflow            # all cases (~15 min on one busy core)
  robustness.py --capsflow build/apps/capsflow --quick    # the fast ones (ctest, ~20 s)
"""
import argparse
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SCENES = os.path.join(ROOT, "apps", "scenes")
SPHERE = os.path.join(SCENES, "sphere_nh_G0.1.toml")
TINY = ["--set", "flow.n=16", "--set", "capsule.refine=1", "--set", "time.vtk_every=0", "-q", "--no-plot"]


class Ctx:
    def __init__(self, exe, work):
        self.exe, self.work = exe, work

    def dir(self, name):
        d = os.path.join(self.work, name)
        shutil.rmtree(d, ignore_errors=True)
        return d

    def run(self, args, timeout=3600, cwd=None):
        p = subprocess.run([self.exe] + args, capture_output=True, text=True, timeout=timeout, cwd=cwd)
        return p.returncode, p.stdout, p.stderr


def summary(d):
    with open(os.path.join(d, "summary.json")) as f:
        return json.load(f)


def last_row(d):
    with open(os.path.join(d, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    return rows[-1], rows


def first_line(err):
    for l in err.splitlines():
        if l.strip() and not l.startswith("  t ="):
            return l.strip()
    return ""


# ---- the cases: (name, quick?, function(ctx) -> (rc, stderr, ok, note)) ----
CASES = []


def case(name, quick=False):
    def reg(f):
        CASES.append((name, quick, f))
        return f
    return reg


def expect(rc, err, want_rc, pattern, extra=True, note=""):
    ok = rc == want_rc and re.search(pattern, err, re.S) is not None and extra
    return rc, err, ok, note


def tiny_run(ctx, name, *more):
    d = ctx.dir(name)
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.1"] + TINY + list(more))
    assert rc == 0, err
    return d


# issue 1: a resume cannot mix runs
@case("1a resume a sphere run with spheroid_0.5.toml", quick=True)
def _(ctx):
    d = tiny_run(ctx, "mix_scene")
    rc, _, err = ctx.run(["shear", os.path.join(SCENES, "spheroid_0.5.toml"), "--out", d, "--resume"] + TINY)
    return expect(rc, err, 2, r"belongs to another run \(capsule\.shape = \"sphere\" there, \"spheroid\" here; capsule\.ratio = 1 there, 0\.5 here")


@case("1b resume with another G", quick=True)
def _(ctx):
    d = tiny_run(ctx, "mix_G")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--resume", "--set", "shell.G=0.2", "--set", "time.t_end=0.1"] + TINY)
    return expect(rc, err, 2, r"shell\.G = 0\.1 there, 0\.2 here")


@case("1c resume with another n", quick=True)
def _(ctx):
    d = tiny_run(ctx, "mix_n")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--resume", "--set", "time.t_end=0.1"] + TINY + ["--set", "flow.n=24"])
    return expect(rc, err, 2, r"flow\.n = 16 there, 24 here")


@case("1d resume with another dt, no --force", quick=True)
def _(ctx):
    d = tiny_run(ctx, "mix_dt")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--resume", "--set", "time.dt=0.01", "--set", "time.t_end=0.2"] + TINY)
    return expect(rc, err, 2, r"time\.dt = 0\.02 there, 0\.01 here.*--force")


@case("1e resume with another dt and --force: says what changed", quick=True)
def _(ctx):
    d = tiny_run(ctx, "mix_dt_force")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--resume", "--force", "--set", "time.dt=0.01", "--set", "time.t_end=0.2"] + TINY)
    return expect(rc, err, 0, r"continuing with changed settings: time\.dt = 0\.02 there, 0\.01 here", summary(d)["t"] == 0.2)


@case("1f resume to a later t_end (allowed, said)", quick=True)
def _(ctx):
    d = tiny_run(ctx, "mix_tend")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--resume", "--set", "time.t_end=0.2"] + TINY)
    s = summary(d)
    return expect(rc, err, 0, r"resuming with time\.t_end = 0\.1 there, 0\.2 here", s["t"] == 0.2 and s["status"] == "completed")


@case("1g resume from a truncated checkpoint", quick=True)
def _(ctx):
    d = tiny_run(ctx, "ckpt_cut")
    p = os.path.join(d, "checkpoint.bin")
    with open(p, "rb") as f:
        b = f.read()
    with open(p, "wb") as f:
        f.write(b[: len(b) // 2])
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--resume", "--set", "time.t_end=0.1"] + TINY)
    return expect(rc, err, 2, r"checkpoint\.bin: (truncated or corrupt|corrupt|damaged) checkpoint")


@case("1i resume from a checkpoint damaged in place (one byte changed, same size): refused, nothing touched", quick=True)
def _(ctx):
    d = tiny_run(ctx, "ckpt_flip")
    p = os.path.join(d, "checkpoint.bin")
    with open(p, "rb") as f:
        b = bytearray(f.read())
    b[len(b) // 3] ^= 0x10  # a byte in the middle of the time-stepping state
    with open(p, "wb") as f:
        f.write(b)

    def contents():
        out = {}
        for root, _, files in os.walk(d):
            for name in files:
                if name == ".capsflow.lock":  # (the directory's lock, taken by every run: not a result)
                    continue
                with open(os.path.join(root, name), "rb") as f:
                    out[os.path.relpath(os.path.join(root, name), d)] = (os.stat(os.path.join(root, name)).st_mtime_ns, f.read())
        return out

    before = contents()
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--resume", "--set", "time.t_end=0.2"] + TINY)
    untouched = contents() == before
    return expect(rc, err, 2, r"checkpoint\.bin: damaged checkpoint", untouched, "other files untouched" if untouched else "FILES CHANGED")


@case("1h resume from a checkpoint of an older capsflow", quick=True)
def _(ctx):
    d = tiny_run(ctx, "ckpt_old")
    with open(os.path.join(d, "checkpoint.bin"), "wb") as f:
        f.write(b"CAPSCKP2" + bytes(100))
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--resume", "--set", "time.t_end=0.1"] + TINY)
    return expect(rc, err, 2, r"older capsflow")


# issue 2: an explicit step that blows up
BLOW = ["--set", "flow.n=48", "--set", "capsule.refine=3", "--set", 'time.integrator="euler"', "--set", "time.adaptive=false",
        "--set", "time.dt=0.08", "--set", "shell.G=0.0125", "-q", "--no-plot"]


@case("2a euler dt=0.08 G=0.0125 48^3 (the issue's case): detected, rolled back, retried smaller")
def _(ctx):
    d = ctx.dir("blow")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d] + BLOW)
    s = summary(d)
    ok = "kernel's reach" not in err and re.search(r"exploding state|back to the last sound state", err) and s["retries"] > 0 \
        and not s["checks"]["passed"]
    return rc, err, rc == 0 and bool(ok), f"retries {s['retries']}, checks failed: {[f['check'] for f in s['checks']['failed']]}"


@case("2b the same with --strict: stops at the first failed check")
def _(ctx):
    d = ctx.dir("blow_strict")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--strict"] + BLOW)
    s = summary(d)
    return expect(rc, err, 2, r"run check \w+ failed", s["status"] == "failed" and os.path.exists(os.path.join(d, "checkpoint.bin")))


@case("2c the same without room to retry (dt_min_factor = 1): exit 2, summary, checkpoint, hint")
def _(ctx):
    d = ctx.dir("blow_nomin")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.dt_min_factor=1"] + BLOW)
    s = summary(d)
    ok = s["status"] == "failed" and s["failure"]["cause"] in ("exploding state", "broken state") and "jfnk" in s["failure"]["hint"]
    return expect(rc, err, 2, r"(went unstable|blew up).*jfnk.*checkpoint\.bin", ok and "kernel's reach" not in err,
                  f"cause: {s['failure']['cause']}")


@case("2d tiny euler blow-up without room to retry", quick=True)
def _(ctx):
    d = ctx.dir("blow_tiny")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", 'time.integrator="euler"', "--set", "time.adaptive=false",
                          "--set", "time.dt=0.1", "--set", "shell.G=0.003", "--set", "time.t_end=3", "--set", "time.dt_min_factor=1"] + TINY)
    s = summary(d)
    return expect(rc, err, 2, r"(went unstable|blew up)", s["status"] == "failed", f"cause: {s['failure']['cause']}")


# issue 3: wrong answers say so
@case("3a euler dt=0.2: 34 % volume change is warned")
def _(ctx):
    d = ctx.dir("euler02")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", 'time.integrator="euler"', "--set", "time.adaptive=false",
                          "--set", "time.dt=0.2", "-q", "--no-plot"])
    s = summary(d)
    fails = [f["check"] for f in s["checks"]["failed"]]
    return expect(rc, err, 0, r"warning: run check volume_change failed", "volume_change" in fails,
                  f"max |dV/V| {s['max_abs_volume_change']:.3f}; failed: {fails}")


@case("3b euler dt=0.2 with --strict: exit 2 naming the check")
def _(ctx):
    d = ctx.dir("euler02_strict")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", 'time.integrator="euler"', "--set", "time.adaptive=false",
                          "--set", "time.dt=0.2", "--strict", "-q", "--no-plot"])
    return expect(rc, err, 2, r"run check volume_change failed.*--strict", summary(d)["failure"]["cause"] == "check")


@case("3c NH G=1.0 to t=60: mesh quality warned (volume iff over its threshold), not steady")
def _(ctx):
    # (with the paper's 3-point kernel this run also gained 6.6 % of volume; the divergence-free
    # kernel, the default since issue 9, holds it, so the volume check must fire only if exceeded)
    d = ctx.dir("g1_t60")
    rc, out, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "shell.G=1.0", "--set", "time.t_end=60", "-q", "--no-plot"])
    s = summary(d)
    fails = [f["check"] for f in s["checks"]["failed"]]
    over = s["max_abs_volume_change"] > s["checks"]["thresholds"]["volume_change"]
    return expect(rc, err, 0, r"warning: run check", "min_angle" in fails and over == ("volume_change" in fails),
                  f"failed: {fails}; min angle {s['final']['min_angle_deg']:.1f}; max |dV/V| {s['max_abs_volume_change']:.4f}; "
                  f"steady: {s['steady']['steady']}")


@case("3d lambda=0.1: warned if and only if |dV/V| exceeds the threshold")
def _(ctx):
    d = ctx.dir("lambda01")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "flow.lambda=0.1", "-q", "--no-plot"])
    s = summary(d)
    fails = [f["check"] for f in s["checks"]["failed"]]
    over = s["max_abs_volume_change"] > s["checks"]["thresholds"]["volume_change"]
    return rc, err, rc == 0 and over == ("volume_change" in fails) and over == ("volume_change" in err), \
        f"max |dV/V| {s['max_abs_volume_change']:.4f}, warned: {'volume_change' in fails}"


@case("3e G=0.6 (oscillates): no steady value, the range instead")
def _(ctx):
    d = ctx.dir("g06")
    rc, out, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "shell.G=0.6", "-q", "--no-plot"])
    st = summary(d)["steady"]
    ok = not st["steady"] and "D_xz" not in st and "not steady" in out
    return rc, err, rc == 0 and ok, f"D in [{st['D_xz_range'][0]:.4f}, {st['D_xz_range'][1]:.4f}]"


@case("3f G=0.1 (the main scene, 32^3): steady by the criterion, checks passed")
def _(ctx):
    d = ctx.dir("g01")
    rc, out, err = ctx.run(["shear", SPHERE, "--out", d, "-q", "--no-plot"])
    s = summary(d)
    ok = s["steady"]["steady"] and s["checks"]["passed"]
    return rc, err, rc == 0 and ok and err.strip() == "", f"steady D {s['steady'].get('D_xz', float('nan')):.4f}"


# issue 4: exact end times, final state recorded
@case("4a t_end = 0.55 ends at 0.55, in the time series", quick=True)
def _(ctx):
    d = ctx.dir("tend055")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.55", "--set", "time.output_every=0.25"] + TINY)
    row, _ = last_row(d)
    return expect(rc, err, 0, r"^$", summary(d)["t"] == 0.55 and float(row["t"]) == 0.55, f"t = {summary(d)['t']}")


@case("4b output_every = 1, t_end = 0.5: the final state is measured", quick=True)
def _(ctx):
    d = ctx.dir("tend05")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.5", "--set", "time.output_every=1"] + TINY)
    s = summary(d)
    row, rows = last_row(d)
    ok = s["t"] == 0.5 and float(row["t"]) == 0.5 and s["max_abs_volume_change"] > 0 and len(rows) == 2
    return expect(rc, err, 0, r"^$", ok, f"max |dV/V| {s['max_abs_volume_change']:.2e}")


@case("4c --stop-at 0.33 stops at 0.33; --resume ends at t_end", quick=True)
def _(ctx):
    d = ctx.dir("stopat")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.5", "--stop-at", "0.33"] + TINY)
    t1 = summary(d)["t"]
    rc2, _, err2 = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.5", "--resume"] + TINY)
    return expect(rc + rc2, err + err2, 0, r"^$", t1 == 0.33 and summary(d)["t"] == 0.5, f"stopped at {t1}")


# issue 5: non-finite or absurd values
def bad_set(key_value, pattern):
    def f(ctx):
        rc, _, err = ctx.run(["shear", SPHERE, "--out", ctx.dir("bad")] + TINY + ["--set", key_value])
        return expect(rc, err, 2, pattern)
    return f


for kv, pat in [("shell.G=inf", r"--set shell\.G: must be a finite number > 0, got inf"),
                ("time.t_end=inf", r"--set time\.t_end: must be a finite number > 0, got inf"),
                ("flow.box=inf", r"--set flow\.box: must be in \(2\.5, 1000\], got inf"),
                ("flow.lambda=inf", r"--set flow\.lambda: must be in \(0, 10000\], got inf"),
                ("capsule.theta0=nan", r"--set capsule\.theta0: must be a finite number, got nan"),
                ("time.dt=-1", r"--set time\.dt: must be a finite number > 0, got -1"),
                ("flow.n=4294967360", r"--set flow\.n: integer out of range, got 4294967360"),
                ("time.vtk_every=0.25", r"time\.vtk_every: must be a multiple of time\.output_every"),
                ("time.dt=1 2", r"--set time\.dt: cannot read the value")]:
    case(f"5 --set {kv}", quick=True)(bad_set(kv, pat))


@case("5 time.dt = inf with fixed steps", quick=True)
def _(ctx):
    rc, _, err = ctx.run(["shear", SPHERE, "--out", ctx.dir("bad"), "--set", "time.adaptive=false", "--set", "time.dt=inf"] + TINY)
    return expect(rc, err, 2, r"time\.dt: must be a finite number > 0, got inf")


@case("5 shell.G = inf in a scene file: file and line named", quick=True)
def _(ctx):
    d = ctx.dir("badfile")
    os.makedirs(d)
    p = os.path.join(d, "s.toml")
    with open(p, "w") as f:
        f.write("[shell]\nG = inf\n")
    rc, _, err = ctx.run(["shear", p, "--out", os.path.join(d, "run")] + TINY)
    return expect(rc, err, 2, re.escape(p) + r":2: shell\.G: must be a finite number > 0, got inf")


@case("5 a directory as the scene", quick=True)
def _(ctx):
    rc, _, err = ctx.run(["shear", SCENES, "--out", ctx.dir("bad")] + TINY)
    return expect(rc, err, 2, r"is a directory, not a scene file")


@case("5 an unknown key in a scene file", quick=True)
def _(ctx):
    d = ctx.dir("badkey")
    os.makedirs(d)
    p = os.path.join(d, "s.toml")
    with open(p, "w") as f:
        f.write("[shell]\nG = 0.1\nGee = 3\n")
    rc, _, err = ctx.run(["shear", p, "--out", os.path.join(d, "run")] + TINY)
    return expect(rc, err, 2, r"s\.toml:3: shell\.Gee: unknown key")


for args, pat in [(["inflate", "--E", "-5"], r"--E: must be a finite number > 0, got -5"),
                  (["inflate", "--E", "nan"], r"--E: must be a finite number > 0, got nan"),
                  (["inflate", "--layers", "4"], r"--layers"),
                  (["mesh", "--size", "0.0001"], r"--size 0\.000100: would give about \d+ elements"),
                  (["mesh", "--theta0", "nan"], r"--theta0: must be a finite number"),
                  (["shear", SPHERE, "--stop-at", "nan"], r"--stop-at: must be a finite number > 0"),
                  (["bench", "shear", "--t-end", "inf"], r"--t-end: must be a finite number > 0, got inf"),
                  (["bench", "fluid", "--n", "4"], r"--n"),
                  (["shear", SPHERE, "--no-such-option"], r"no-such-option"),
                  (["shear", SPHERE, "--force"], r"--force: only with --resume")]:
    case("5 capsflow " + " ".join(a if a != SPHERE else "SCENE" for a in args), quick=True)(
        (lambda a, p: lambda ctx: expect(*ctx.run(a)[0:3:2], 2, p))(args, pat))


# issue 6: user errors are user errors
@case("6a --out is an existing file", quick=True)
def _(ctx):
    d = ctx.dir("outfile")
    os.makedirs(d)
    p = os.path.join(d, "file")
    open(p, "w").close()
    rc, _, err = ctx.run(["shear", SPHERE, "--out", p] + TINY)
    return expect(rc, err, 2, r"--out .*: exists and is not a directory")


@case("6b --out cannot be created", quick=True)
def _(ctx):
    rc, _, err = ctx.run(["shear", SPHERE, "--out", "/proc/capsflow-run"] + TINY)
    return expect(rc, err, 2, r"--out /proc/capsflow-run: (cannot create|the run directory is not writable)")


@case("6c a corrupt timeseries.csv on --resume is restored", quick=True)
def _(ctx):
    d = ctx.dir("ts_corrupt")
    rc0, _, _ = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.2", "--stop-at", "0.1"] + TINY)
    with open(os.path.join(d, "timeseries.csv"), "w") as f:
        f.write("t,D\n0,zzz\n")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.2", "--resume"] + TINY)
    _, rows = last_row(d)
    return expect(rc, err, 0, r"timeseries\.csv was damaged .*restored from checkpoint\.bin", len(rows) == 3, f"{len(rows)} rows")


@case("6d n = 512: refused up front with the memory it needs", quick=True)
def _(ctx):
    t0 = time.time()
    rc, _, err = ctx.run(["shear", SPHERE, "--out", ctx.dir("n512"), "--set", "flow.n=512", "--set", "flow.Re=0.01",
                          "--set", 'time.integrator="jfnk"', "--set", "time.adaptive=false", "-q", "--no-plot"])
    dt = time.time() - t0
    return expect(rc, err, 2, r"flow\.n = 512 .* needs about [\d.]+ GB \(estimated\), but only [\d.]+ GB", dt < 10, f"{dt:.1f} s")


@case("6e an unquoted string in --set is taken as the string", quick=True)
def _(ctx):
    rc, _, err = ctx.run(["shear", SPHERE, "--out", ctx.dir("bare"), "--set", "time.integrator=euler", "--set",
                          "time.adaptive=false", "--set", "time.t_end=0.04"] + TINY)
    # (the scene's time.tolerance has no effect with fixed steps: a warning says so, nothing else)
    return expect(rc, err, 0, r"^(capsflow: warning: [^\n]* has no effect[^\n]*\n)*$")


@case("6f SIGTERM writes a checkpoint like SIGINT; --resume continues")
def _(ctx):
    d = ctx.dir("sigterm")
    args = ["shear", SPHERE, "--out", d, "--set", "flow.n=48", "--set", "capsule.refine=3", "-q", "--no-plot"]
    p = subprocess.Popen([ctx.exe] + args, stderr=subprocess.PIPE, text=True)
    ts, t0 = os.path.join(d, "timeseries.csv"), time.time()
    while time.time() - t0 < 120 and p.poll() is None:  # signal once the run is under way (not a fixed
        time.sleep(0.1)                                  # delay: a faster build could finish before it)
        if os.path.exists(ts):
            with open(ts) as f:
                if sum(1 for _ in f) > 5:
                    break
    p.send_signal(signal.SIGTERM)
    err = p.communicate()[1]
    rc = p.returncode
    s = summary(d)
    rc2, _, err2 = ctx.run(args + ["--resume"])
    return expect(rc, err, 2, r"interrupted at t = .*checkpoint written", s["status"] == "interrupted" and rc2 == 0
                  and summary(d)["t"] == 10, f"interrupted at t = {s['t']:.2f}, resumed to {summary(d)['t']}")


@case("6g SIGINT, then kill -9, then --resume: the same result as an unbroken run")
def _(ctx):
    base = ["--set", "flow.n=32", "--set", "capsule.refine=3", "--set", "time.t_end=6", "--set", "time.checkpoint_every=5",
            "-q", "--no-plot"]
    full = ctx.dir("unbroken")
    t0 = time.time()
    ctx.run(["shear", SPHERE, "--out", full] + base)
    wall = time.time() - t0
    d = ctx.dir("killed")
    p = subprocess.Popen([ctx.exe, "shear", SPHERE, "--out", d] + base, stderr=subprocess.DEVNULL)
    time.sleep(0.3 * wall)
    p.send_signal(signal.SIGINT)
    rc = p.wait()
    t_int = summary(d)["t"]
    p = subprocess.Popen([ctx.exe, "shear", SPHERE, "--out", d, "--resume"] + base, stderr=subprocess.DEVNULL)
    time.sleep(0.3 * wall)
    p.kill()
    p.wait()
    rc2, _, err = ctx.run(["shear", SPHERE, "--out", d, "--resume"] + base)
    a, b = summary(full), summary(d)
    same = a["final"] == b["final"] and a["steps"] == b["steps"]
    with open(os.path.join(full, "timeseries.csv")) as f1, open(os.path.join(d, "timeseries.csv")) as f2:
        strip = lambda rows: [r.split(",")[:12] + r.split(",")[13:] for r in rows]  # noqa: E731 (not the wall clock)
        same = same and strip(f1.read().splitlines()) == strip(f2.read().splitlines())
    return rc2, err, rc == 2 and rc2 == 0 and same, f"SIGINT at t = {t_int:.2f}; final D {b['final']['D_xz']:.10f} vs " \
        f"{a['final']['D_xz']:.10f}, time series identical: {same}"


@case("6h capsule.mesh_file is relative to the scene file", quick=True)
def _(ctx):
    d = ctx.dir("meshrel")
    os.makedirs(os.path.join(d, "scene", "meshes"))
    shutil.copy(os.path.join(ROOT, "fuzz", "corpus", "msh", "sphere_msh41.msh"), os.path.join(d, "scene", "meshes", "c.msh"))
    with open(os.path.join(d, "scene", "s.toml"), "w") as f:
        f.write('[capsule]\nmesh_file = "meshes/c.msh"\n[flow]\nn = 16\n[time]\nt_end = 0.04\nvtk_every = 0\n')
    rc, _, err = ctx.run(["shear", "scene/s.toml", "--out", "run", "-q", "--no-plot"], cwd=d)
    return expect(rc, err, 0, r"^$", summary(os.path.join(d, "run"))["nodes"] > 0)


@case("6i a .msh file that is not a mesh", quick=True)
def _(ctx):
    d = ctx.dir("badmsh")
    os.makedirs(d)
    p = os.path.join(d, "x.msh")
    with open(p, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0\n$EndNodes\n")
    rc, _, err = ctx.run(["mesh", "--msh", p])
    return expect(rc, err, 2, re.escape(p) + r": ")


# issue 7 (long runs) are verification/robustness/long_runs.sh; here the reduced check that a run says so
def files_of(d):
    out = {}
    for root, _, files in os.walk(d):
        for name in files:
            if name != ".capsflow.lock":
                with open(os.path.join(root, name), "rb") as f:
                    out[os.path.relpath(os.path.join(root, name), d)] = f.read()
    return out


@case("6j a second run into a directory that holds a run: refused (exit 2), nothing touched", quick=True)
def _(ctx):
    d = tiny_run(ctx, "held")
    before = files_of(d)
    rc, _, err = ctx.run(["shear", os.path.join(SCENES, "spheroid_0.5.toml"), "--out", d, "--set", "time.t_end=0.1"] + TINY)
    same = files_of(d) == before
    return expect(rc, err, 2, r"holds a run of .* completed at t = 0\.1 .*--resume.*--overwrite", same,
                  "untouched" if same else "FILES CHANGED")


@case("6k --overwrite replaces the run: its files first, so no stale snapshots", quick=True)
def _(ctx):
    d = ctx.dir("overwritten")
    tiny = ["--set", "flow.n=16", "--set", "capsule.refine=1", "--set", "time.output_every=0.1", "--set",
            "time.vtk_every=0.1", "-q", "--no-plot"]
    rc0, _, _ = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.6"] + tiny)
    n0 = len(os.listdir(os.path.join(d, "snapshots")))
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.2", "--overwrite"] + tiny)
    n1 = len(os.listdir(os.path.join(d, "snapshots")))
    return expect(rc0 + rc, err, 0, r"^$", n0 == 7 and n1 == 3 and summary(d)["t"] == 0.2, f"snapshots {n0} -> {n1}")


@case("6l two runs into one new directory at once: one is refused naming the other", quick=True)
def _(ctx):
    d = ctx.dir("twice")
    args = ["shear", SPHERE, "--out", d, "--set", "flow.n=48", "--set", "capsule.refine=3", "-q", "--no-plot"]
    first = subprocess.Popen([ctx.exe] + args, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    while time.time() - t0 < 30 and not os.path.exists(os.path.join(d, ".capsflow.lock")):
        time.sleep(0.005)
    running = first.poll() is None
    rc, _, err = ctx.run(args)
    first.communicate()
    return expect(rc, err, 2, r"another capsflow is writing this run directory \(process \d+",
                  running and first.returncode == 0, f"first run exit {first.returncode}")


@case("6m --resume --out DIR alone resumes from the run's own scene, bit for bit, saying from which t", quick=True)
def _(ctx):
    a, b = ctx.dir("whole"), ctx.dir("split")
    base = ["shear", SPHERE, "--set", "time.t_end=0.4", "--set", "time.adaptive=false", "--set", "time.dt=0.02"] + TINY
    ctx.run(base + ["--out", a])
    ctx.run(base + ["--out", b, "--stop-at", "0.2"])  # (at a step: the steps are those of the whole run)
    rc, _, err = ctx.run(["shear", "--resume", "--out", b, "--no-plot"])
    same = [r["D_xz"] for r in last_row(a)[1]] == [r["D_xz"] for r in last_row(b)[1]] and summary(b)["t"] == 0.4
    return expect(rc, err, 0, r"resuming .* from t = 0\.2", same, "time series identical" if same else "D DIFFERS")


@case("6n a run's scene.toml names its mesh by an absolute path: it runs from another directory", quick=True)
def _(ctx):
    d = ctx.dir("meshrun")
    os.makedirs(d)
    msh = os.path.join(ROOT, "fuzz", "corpus", "msh", "sphere_msh41.msh")
    tiny = ["--set", "flow.n=16", "--set", "time.vtk_every=0", "-q", "--no-plot"]
    rc, _, err = ctx.run(["shear", SPHERE, "--set", f'capsule.mesh_file="{msh}"', "--set", "time.t_end=0.1",
                          "--out", os.path.join(d, "R")] + tiny)
    rc2, _, err2 = ctx.run(["shear", "R/scene.toml", "--out", "R2"] + tiny, cwd=d)  # from the run's parent
    rc3, _, err3 = ctx.run(["shear", os.path.join(d, "R", "scene.toml"), "--out", os.path.join(d, "R3")] + tiny, cwd=HERE)
    shape = summary(os.path.join(d, "R"))["shape"]
    return expect(rc + rc2 + rc3, err + err2 + err3, 0, r"^$", shape.startswith("mesh file /"), f"shape: {shape[:40]}")


def two_bodies(ctx, name, c0, c1, extra=""):
    d = ctx.dir(name)
    os.makedirs(d, exist_ok=True)
    path = os.path.join(d, "two.toml")
    with open(path, "w") as f:
        f.write(f"[[capsule]]\nrefine = 1\ncenter = {c0}\n\n[[capsule]]\nrefine = 1\ncenter = {c1}\n{extra}\n"
                "[flow]\nn = 16\n[time]\nt_end = 0.1\n")
    return path, os.path.join(d, "R")


@case("8a overlapping initial bodies, also across the periodic seam: refused naming both", quick=True)
def _(ctx):
    p, r = two_bodies(ctx, "overlap", "[4.0, 5.0, 0.0]", "[5.5, 5.0, 0.0]")
    rc, _, err = ctx.run(["shear", p, "--out", r, "-q", "--no-plot"])
    p2, r2 = two_bodies(ctx, "overlap_seam", "[0.3, 5.0, 0.0]", "[9.5, 5.0, 0.0]")
    rc2, _, err2 = ctx.run(["shear", p2, "--out", r2, "-q", "--no-plot"])
    ok = re.search(r"capsule\[0\] and capsule\[1\] overlap at the start \(across the periodic boundary\)", err2) is not None
    return expect(rc, err, 2, r"two\.toml: capsule\[0\] and capsule\[1\] overlap at the start", ok and rc2 == 2 and not os.path.exists(r))


@case("8b a body outside the channel, one wider than the box: refused naming it", quick=True)
def _(ctx):
    p, r = two_bodies(ctx, "outside", "[5.0, 5.0, 0.0]", "[2.0, 2.0, 4.6]")
    rc, _, err = ctx.run(["shear", p, "--out", r, "-q", "--no-plot", "--set", 'flow.background="poiseuille"'])
    d = ctx.dir("wide")
    rc2, _, err2 = ctx.run(["shear", SPHERE, "--out", d, "--set", "capsule.radius=5.5", "--set", "flow.box=10", "-q", "--no-plot"] + TINY)
    ok = rc2 == 2 and re.search(r"capsule\[0\] is 11 x 11 across, not less than the periodic box", err2) is not None
    return expect(rc, err, 2, r"capsule\[1\] reaches z = 5\.6, outside the walls at z = -\+5", ok)


@case("8c a suspension denser than random addition reaches: refused with the fraction reached", quick=True)
def _(ctx):
    out = os.path.join(ctx.dir("dense"), "s.toml")
    rc, _, err = ctx.run(["suspension", SPHERE, "--phi", "0.4", "--out", out])
    return expect(rc, err, 2, r"volume fraction 0\.4 \(\d+ bodies\): random addition placed only \d+", not os.path.exists(out))


@case("7 a volume threshold below the run's leak: warned and recorded", quick=True)
def _(ctx):
    d = ctx.dir("leak")
    rc, _, err = ctx.run(["shear", SPHERE, "--out", d, "--set", "time.t_end=0.3", "--set", "checks.volume_change=1e-6"] + TINY)
    row, _ = last_row(d)
    s = summary(d)
    return expect(rc, err, 0, r"warning: run check volume_change failed at t = ", "volume_change" in row["checks"]
                  and not s["checks"]["passed"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--capsflow", default=os.path.join(ROOT, "build", "apps", "capsflow"))
    ap.add_argument("--work", default="/tmp/capsflow-robustness")
    ap.add_argument("--results", default=os.path.join(os.environ.get("VERIFICATION_OUT", os.path.join(ROOT, "out", "verification")),
                                                      "robustness"))
    ap.add_argument("--quick", action="store_true", help="only the fast cases (ctest)")
    ap.add_argument("--only", help="regular expression: run the matching cases")
    a = ap.parse_args()
    ctx = Ctx(os.path.abspath(a.capsflow), a.work)
    os.makedirs(a.work, exist_ok=True)
    table = []
    for name, quick, f in CASES:
        if (a.quick and not quick) or (a.only and not re.search(a.only, name)):
            continue
        t0 = time.time()
        try:
            rc, err, ok, note = f(ctx)
        except Exception as e:  # a case that cannot even be judged is bad
            rc, err, ok, note = -1, "", False, f"{type(e).__name__}: {e}"
        row = {"case": name, "exit": rc, "stderr": first_line(err)[:110], "verdict": "good" if ok else "BAD",
               "note": note, "seconds": round(time.time() - t0, 1)}
        table.append(row)
        print(f"{row['verdict']:4} {rc:3}  {name[:62]:62}  {row['stderr'][:100]}" + (f"  [{note}]" if note else ""), flush=True)
    bad = [r for r in table if r["verdict"] != "good"]
    print(f"\n{len(table) - len(bad)} of {len(table)} cases good")
    if not a.quick and not a.only:
        os.makedirs(a.results, exist_ok=True)
        with open(os.path.join(a.results, "robustness.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(table[0]))
            w.writeheader()
            w.writerows(table)
        with open(os.path.join(a.results, "robustness.json"), "w") as f:
            json.dump({"cases": table, "good": len(table) - len(bad), "total": len(table)}, f, indent=1)
        plot(table, os.path.join(a.results, "robustness.png"))
    return 1 if bad else 0


def plot(table, out):
    sys.path.insert(0, os.path.join(HERE, "..", "plots"))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from plot_common import save_atomic
    fig, ax = plt.subplots(figsize=(16, 0.3 * len(table) + 1))
    ax.axis("off")
    cells = [[r["case"][:70], r["exit"], r["stderr"][:90], r["verdict"]] for r in table]
    t = ax.table(cellText=cells, colLabels=["case", "exit", "first line of stderr", "verdict"], loc="center",
                 cellLoc="left", colWidths=[0.36, 0.04, 0.54, 0.06])
    t.auto_set_font_size(False)
    t.set_fontsize(6.5)
    for i, r in enumerate(table):
        t[i + 1, 3].set_facecolor("#b7e4b7" if r["verdict"] == "good" else "#f4a6a6")
    ax.set_title("capsflow robustness cases (verification/robustness/robustness.py)", fontsize=9)
    save_atomic(fig, out)


if __name__ == "__main__":
    sys.exit(main())
