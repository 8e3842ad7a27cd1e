"""One paper figure on two grids: the numbers of figNN.json of each (plot_paper.py writes them) side
by side per run — D and theta/pi over the last 20 % of the run, the motion by the theta criterion and
by the tracked axis, the smallest angle, the inverted elements — and the differences.

    /usr/bin/python3 verification/paper/compare_grids.py fig16 A.json B.json [out.md]
"""
import csv
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import paperlib as pl  # noqa: E402


def axis_and_checks(run_name, res):
    d = os.path.join(res, "runs", run_name)
    if not os.path.exists(os.path.join(d, "timeseries.csv")):
        return None, None
    run = pl.Run(d)
    ax = pl.classify_axis(run)
    with open(os.path.join(d, "timeseries.csv")) as f:
        inv = sum(1 for r in csv.DictReader(f) if "inverted_elements" in r["checks"])
    return ax, inv


def main():
    fig, a_path, b_path = sys.argv[1:4]
    A, B = json.load(open(a_path)), json.load(open(b_path))
    rows = []
    hdr = (f"| case | D {A['tag']} | D {B['tag']} | ΔD | θ/π {A['tag']} | θ/π {B['tag']} | motion {A['tag']} | "
           f"motion {B['tag']} | axis {B['tag']} | min angle (°) {A['tag']} / {B['tag']} | inverted outputs {B['tag']} | wall {B['tag']} (s) |")
    print(hdr)
    print("|" + "---|" * hdr.count("|")[:-1] if False else "|---|---|---|---|---|---|---|---|---|---|---|---|")
    for case, rb in B["runs"].items():
        ra = A["runs"].get(case)
        if ra is None:
            continue
        ax, inv = axis_and_checks(rb["validity"]["run"], pl.RES)
        dD = rb["D_mean_last20"] - ra["D_mean_last20"]
        r = {"case": case, "D_a": ra["D_mean_last20"], "D_b": rb["D_mean_last20"], "dD": dD,
             "theta_a": ra["theta_over_pi_mean_last20"], "theta_b": rb["theta_over_pi_mean_last20"],
             "motion_a": ra["motion"]["motion"], "motion_b": rb["motion"]["motion"],
             "axis_b": ax.get("motion") if ax else None,
             "min_angle_a": ra["validity"]["lowest_min_angle_deg"], "min_angle_b": rb["validity"]["lowest_min_angle_deg"],
             "inverted_outputs_b": inv, "wall_b": rb["validity"]["wall_s"]}
        rows.append(r)
        th = lambda x: "(runs on)" if x is None else f"{x:+.4f}"
        print(f"| {case} | {r['D_a']:.4f} | {r['D_b']:.4f} | {dD:+.4f} | {th(r['theta_a'])} | {th(r['theta_b'])} | "
              f"{r['motion_a']} | {r['motion_b']} | {r['axis_b']} | {r['min_angle_a']:.1f} / {r['min_angle_b']:.1f} | "
              f"{inv} | {r['wall_b']:.0f} |")
    out = os.path.join(pl.RES, "figures", f"{fig}_{A['tag']}_vs_{B['tag']}.json")
    with open(out, "w") as f:
        json.dump(rows, f, indent=2)


if __name__ == "__main__":
    main()
