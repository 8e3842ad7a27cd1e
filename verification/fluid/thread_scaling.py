#!/usr/bin/env python3
"""Wall time of a capsule run's time loop (summary.json cost.wall_seconds: setup excluded) on 1 and
2 threads, for one or more capsflow binaries, every (binary, threads) pair interleaved in each
repeat (the machine is shared). Prints medians, the 2-thread speed-up per binary and the ratio of
the binaries; checks that every run of a binary gives the same final D bit for bit. Writes OUT.csv,
OUT.json and OUT.png.

  /usr/bin/python3 verification/fluid/thread_scaling.py --out verification/results/fluid/threads_n96 \\
      --bin new=build/apps/capsflow --bin before=/tmp/before/build/apps/capsflow --repeats 5 \\
      -- apps/scenes/sphere_nh_G0.1.toml --set flow.n=96 --set capsule.refine=4 --set time.t_end=2

--pause stops (SIGSTOP) every other process named capsflow, cc1plus, ctest, make or gmake and the
scripts (bash x.sh, python3 x.py) that launched them, up to the first ancestor that is not such a
script; they are continued when the measurement ends, also on SIGINT / SIGTERM (not on SIGKILL).
Their wall times grow by the pause: say so where you quote them.
"""
import argparse
import csv
import json
import os
import signal
import statistics
import subprocess
import re
import sys
import tempfile



def write_atomic(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


JOBS = ["capsflow", "cc1plus", "ctest", "make", "gmake"]  # process names (exact) of other jobs
SCRIPT = re.compile(r"^(/usr/bin/)?(ba)?sh \S+\.sh\b|^(/usr/bin/)?python3 \S+\.py\b")  # scripts that launch them


def others():
    """Other jobs: processes named in JOBS, and the scripts (bash x.sh, python3 x.py) that launched
    them, walking up while the parent is such a script; never this process or its ancestors, never
    an interactive shell."""
    def parent(q):
        with open(f"/proc/{q}/stat") as f:
            return int(f.read().rsplit(")", 1)[1].split()[1])

    def cmd(q):
        with open(f"/proc/{q}/cmdline", "rb") as f:
            return f.read().replace(b"\0", b" ").decode(errors="replace").strip()

    me, p = set(), os.getpid()
    while p > 1:  # this process and its ancestors
        me.add(p)
        p = parent(p)
    found = []
    for name in JOBS:
        out = subprocess.run(["pgrep", "-x", name], capture_output=True, text=True).stdout
        for q in (int(x) for x in out.split()):
            try:
                while q > 1 and q not in me and q not in found:
                    found.append(q)
                    q = parent(q)
                    if not SCRIPT.match(cmd(q)):
                        break
            except (FileNotFoundError, ProcessLookupError):
                pass
    return [q for q in found if q not in me]


def plot(out, rows, names, threads):
    """Every repeat's time loop (dots) and the median (bar) per binary and thread count: OUT.png."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    for k, name in enumerate(names):
        for j, t in enumerate(threads):
            w = [x["wall_s"] for x in rows if x["bin"] == name and x["threads"] == t]
            xpos = k * (len(threads) + 1) + j
            ax.plot([xpos] * len(w), w, "o", ms=3, color=f"C{j}", label=f"{t} thread(s)" if k == 0 else None)
            ax.plot([xpos - 0.3, xpos + 0.3], [statistics.median(w)] * 2, "k-", lw=2)
    ax.set_xticks([k * (len(threads) + 1) + (len(threads) - 1) / 2 for k in range(len(names))])
    ax.set_xticklabels(names)
    ax.set_ylabel("time loop [s]")
    ax.set_title("every repeat (dots) and the median (bar)", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out + ".tmp.png", dpi=100)
    os.replace(out + ".tmp.png", out + ".png")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", action="append", default=[], help="name=path of a capsflow binary")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", required=True)
    ap.add_argument("--pause", action="store_true")
    ap.add_argument("--replot", action="store_true", help="only redraw OUT.png from OUT.csv")
    ap.add_argument("scene", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    if a.replot:
        with open(a.out + ".csv") as f:
            rows = [dict(r, threads=int(r["threads"]), wall_s=float(r["wall_s"])) for r in csv.DictReader(f)]
        names = list(dict.fromkeys(r["bin"] for r in rows))
        plot(a.out, rows, names, sorted({r["threads"] for r in rows}))
        return
    scene = [x for x in a.scene if x != "--"]
    bins = [b.split("=", 1) for b in a.bin]
    threads = [int(t) for t in a.threads.split(",")]
    rows, paused = [], []
    if a.pause:
        paused = others()

        def resume_and_exit(sig, _frame):
            for q in paused:
                try:
                    os.kill(q, signal.SIGCONT)
                except ProcessLookupError:
                    pass
            sys.exit(128 + sig)

        signal.signal(signal.SIGINT, resume_and_exit)
        signal.signal(signal.SIGTERM, resume_and_exit)
        for p in paused:
            os.kill(p, signal.SIGSTOP)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            for r in range(a.repeats):
                for name, path in bins:
                    for t in threads:
                        d = os.path.join(tmp, f"{name}_{t}_{r}")
                        env = dict(os.environ, OMP_NUM_THREADS=str(t))
                        subprocess.run([path, "shear", *scene, "--threads", str(t), "--out", d], check=True, env=env,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                        s = json.load(open(os.path.join(d, "summary.json")))
                        rows.append({"bin": name, "threads": t, "repeat": r, "wall_s": s["cost"]["wall_seconds"],
                                     "final_D": s["final"]["D_xz"], "steps": s.get("steps", 0)})
                        print(f"  {name:8s} {t} thr  {rows[-1]['wall_s']:.3f} s", flush=True)
    finally:
        for p in paused:
            try:
                os.kill(p, signal.SIGCONT)
            except ProcessLookupError:
                pass
    med = {}
    for name, _ in bins:
        for t in threads:
            med[(name, t)] = statistics.median(x["wall_s"] for x in rows if x["bin"] == name and x["threads"] == t)
    Ds = {name: sorted({x["final_D"] for x in rows if x["bin"] == name}) for name, _ in bins}
    same = all(len(v) == 1 for v in Ds.values())
    summary = {"scene": scene, "repeats": a.repeats, "paused_others": len(paused), "same_D_per_binary": same,
               "final_D": Ds, "median_wall_s": {f"{n}_{t}": v for (n, t), v in med.items()}}
    print(f"median wall of the time loop [s] ({a.repeats} repeats, {f'{len(paused)} other jobs paused' if paused else ('no other job found to pause' if a.pause else 'others not paused')}):")
    for name, _ in bins:
        line = "  ".join(f"{t} thr {med[(name, t)]:.3f}" for t in threads)
        sp = med[(name, threads[0])] / med[(name, threads[-1])]
        summary[f"speedup_{name}"] = sp
        print(f"  {name:8s} {line}   speed-up {threads[-1]}/{threads[0]} thr: {sp:.2f}x")
    if len(bins) > 1:
        for t in threads:
            ratio = med[(bins[1][0], t)] / med[(bins[0][0], t)]
            summary[f"ratio_{bins[1][0]}_over_{bins[0][0]}_{t}thr"] = ratio
            print(f"  {bins[1][0]} / {bins[0][0]} on {t} thr: {ratio:.2f}x")
    print("final D bitwise the same on every thread count and repeat, per binary:", same, Ds)
    table = "bin,threads,repeat,wall_s,final_D\n" + "".join(
        f"{x['bin']},{x['threads']},{x['repeat']},{x['wall_s']},{x['final_D']!r}\n" for x in rows)
    write_atomic(a.out + ".csv", table)
    write_atomic(a.out + ".json", json.dumps(summary, indent=2) + "\n")
    plot(a.out, rows, [n for n, _ in bins], threads)


if __name__ == "__main__":
    main()
