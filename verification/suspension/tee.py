"""Shared by the suspension tables: their options, a printer to the terminal and a file, the store step."""
import os
import sys


class Tee:
    """Print to the terminal and keep a copy in a file (OUT.txt), written atomically on close."""

    def __init__(self, path):
        os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
        self.f, self.out = open(path + ".tmp", "w"), sys.__stdout__
        self.path = path

    def write(self, s):
        self.out.write(s)
        self.f.write(s)

    def flush(self):
        self.out.flush()

    def close(self):
        self.f.close()
        os.replace(self.path + ".tmp", self.path)
        sys.stdout = self.out


def table_args(res, name):
    """The tables' options (--runs, --out, --store) and the printer: stdout goes to OUT.txt as well."""
    import argparse

    ap = argparse.ArgumentParser()
    ap.add_argument("--runs", default=os.path.join(res, name))
    ap.add_argument("--out", default=os.path.join(res, name))
    ap.add_argument("--store", action="store_true", help="copy OUT.{txt,csv,json,png} into verification/results/suspension/")
    a = ap.parse_args()
    sys.stdout = Tee(a.out + ".txt")
    return a


def finish(a, root):
    """Closes OUT.txt; with --store copies OUT.{txt,csv,json,png} into verification/results/suspension/."""
    import shutil

    sys.stdout.close()  # (the table in OUT.txt ends here)
    print("wrote", a.out + ".{txt,csv,json,png}")
    if a.store:
        dest = os.path.join(root, "verification", "results", "suspension")
        os.makedirs(dest, exist_ok=True)
        for ext in ("txt", "csv", "json", "png"):
            if os.path.exists(f"{a.out}.{ext}"):
                shutil.copy(f"{a.out}.{ext}", dest)
        print("stored in", os.path.normpath(dest))
