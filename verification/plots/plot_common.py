"""Shared by the plot scripts: write a figure atomically (a reader never sees a half-written PNG)."""
import os


def save_atomic(fig, out, dpi=100):
    fig.savefig(out + ".tmp.png", dpi=dpi)
    os.replace(out + ".tmp.png", out)
