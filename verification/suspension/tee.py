"""Shared by the suspension tables: print to the terminal and keep a copy in a file."""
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
