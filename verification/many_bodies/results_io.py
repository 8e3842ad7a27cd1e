"""Shared by the many-body tables: the CSV and JSON of a table, and the copy into verification/results."""
import csv, json, os, shutil


def write_table(out, name, rows, summary):
    """out/name.csv (one row per run) and out/name.json (summary)."""
    with open(os.path.join(out, name + ".csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(out, name + ".json"), "w") as f:
        json.dump(summary, f, indent=1)


def copy_results(out, name):
    """out/name.{csv,json,png} into verification/results/many_bodies/."""
    dest = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results", "many_bodies")
    os.makedirs(dest, exist_ok=True)
    for ext in ("csv", "json", "png"):
        shutil.copy(os.path.join(out, f"{name}.{ext}"), dest)
