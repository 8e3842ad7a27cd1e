#!/usr/bin/env python3
"""Wall time of a capsule run's time loop (summary.json cost.wall_seconds: setup excluded) on 1 and
2 threads, for one or more capsflow binaries, every (binary, threads) pair interleaved in each
repeat (the machine is shared). Prints medians, the 2-thread speed-up per binary and the ratio of
the binaries; checks that every run of a binary gives the same final D bit for bit. Writes OUT.csv, OUT.json.

  /usr/bin/python3 verification/fluid/thread_scaling.py --out verification/results/fluid/threads_n96 \\
      --bin new=build/apps/capsflow --bin before=/tmp/before/build/apps/capsflow --repeats 5 \\
      -- apps/scenes/sphere_nh_G0.1.toml --set flow.n=96 --set capsule.refine=4 --set time.t_end=2

--pause stops every other capsflow / compiler / ctest process and the verification scripts that
launch runs (SIGSTOP) for the measurement and
resumes them after (their wall times grow by the pause: say so where you quote them).
"""
import argparse
import json
import os
import signal
import statistics
import subprocess
import tempfile



def write_atomic(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def others():
    """Other jobs: capsflow runs, compilers, ctest and the scripts that launched them (up to the
    interactive shell, which is left running)."""
    out = subprocess.run(["pgrep", "-f", "capsflow|cc1plus|ctest|make|verification/"], capture_output=True,
                         text=True).stdout
    def parent(q):
        with open(f"/proc/{q}/stat") as f:
            return int(f.read().rsplit(")", 1)[1].split()[1])

    def cmd(q):
        with open(f"/proc/{q}/cmdline", "rb") as f:
            return f.read().replace(b"\0", b" ").decode(errors="replace")

    me, p = set(), os.getpid()
    while p > 1:  # this process and its ancestors
        me.add(p)
        p = parent(p)
    found = []
    for q in (int(x) for x in out.split()):
        try:
            chain = []
            while q > 1 and q not in me and "/dev/fd/" not in cmd(q):  # + the scripts that launched it
                chain.append(q)
                q = parent(q)
            if q not in me:
                found += [c for c in chain if c not in found]
        except (FileNotFoundError, ProcessLookupError):
            pass
    return found


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", action="append", required=True, help="name=path of a capsflow binary")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", required=True)
    ap.add_argument("--pause", action="store_true")
    ap.add_argument("scene", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    scene = [x for x in a.scene if x != "--"]
    bins = [b.split("=", 1) for b in a.bin]
    threads = [int(t) for t in a.threads.split(",")]
    rows, paused = [], []
    if a.pause:
        paused = others()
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
    csv = "bin,threads,repeat,wall_s,final_D\n" + "".join(
        f"{x['bin']},{x['threads']},{x['repeat']},{x['wall_s']},{x['final_D']!r}\n" for x in rows)
    write_atomic(a.out + ".csv", csv)
    write_atomic(a.out + ".json", json.dumps(summary, indent=2) + "\n")


if __name__ == "__main__":
    main()
