"""Shared by the plot scripts: write a figure atomically (a reader never sees a half-written PNG)."""
import os


def pyplot():
    """matplotlib.pyplot on the Agg backend, or None (with a message) if matplotlib is missing."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not available: no plot")
        return None
    return plt


def save_atomic(fig, out, dpi=100):
    fig.savefig(out + ".tmp.png", dpi=dpi)
    os.replace(out + ".tmp.png", out)


def read_reference(path, G):
    """(t, D) points of a digitised reference curve file (columns G, t, D after '#' lines) at G."""
    import csv
    pts = []
    with open(path) as f:
        for r in csv.reader(line for line in f if not line.startswith("#")):
            try:
                if abs(float(r[0]) - G) < 1e-9:
                    pts.append((float(r[1]), float(r[2])))
            except (ValueError, IndexError):
                pass  # the header row
    return sorted(pts)


def write_table(out, rows, extra):
    """OUT.csv (the union of the rows' keys, G and t first) and OUT.json ({"rows": rows, **extra}),
    each written atomically."""
    import json
    keys = sorted({k for r in rows for k in r}, key=lambda k: (k not in ("G", "t"), k))
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    with open(out + ".csv.tmp", "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join("" if r.get(k) is None else str(r[k]) for k in keys) + "\n")
    os.replace(out + ".csv.tmp", out + ".csv")
    with open(out + ".json.tmp", "w") as f:
        json.dump({"rows": rows, **extra}, f, indent=1)
    os.replace(out + ".json.tmp", out + ".json")
