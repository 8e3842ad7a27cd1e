"""Plot of mobility_spectrum.csv (coupling/tests/test_mobility_spectrum.cpp): the local model's ratio
rho = c w.Bw / w.Mw on each stiff mode of M K against its stiffness lambda / lambda_max, and the
regularised-Stokeslet model's rho_s = w.M_s w / w.Mw (if the file has it).
    python3 verification/shear/plot_mobility_spectrum.py OUT   -> OUT/mobility_spectrum.png"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "plots"))
from plot_common import save_atomic  # noqa: E402

out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "mobility_spectrum.csv"))))
lam = [float(r["lambda_over_lambda_max"]) for r in rows]
rho = [float(r["rho"]) for r in rows]
fig, ax = plt.subplots(figsize=(6, 4))
ax.loglog(lam, rho, ".", ms=3, label=r"local $c B$: $\rho = c\, w^T B w / w^T M w$")
if rows and "rho_stokeslet" in rows[0]:
    ax.loglog(lam, [float(r["rho_stokeslet"]) for r in rows], ".", ms=3,
              label=r"regularised Stokeslet $M_s$: $w^T M_s w / w^T M w$")
    ax.legend(fontsize=8)
ax.axhline(1.0, color="k", lw=0.8)
ax.set_xlabel(r"stiffness of the mode $\lambda / \lambda_{max}$ (eigenvalues of $M K$)")
ax.set_ylabel(r"model / exact on the mode (1: exact)")
ax.set_title("mobility models against the exact IB mobility M")
fig.tight_layout()
save_atomic(fig, os.path.join(out, "mobility_spectrum.png"))
