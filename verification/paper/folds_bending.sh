#!/usr/bin/env bash
# The flat spheroid's folded elements (b/a = 0.3, G = 0.2, Figs. 13 and 16) against the element
# family and a bending modulus set as physics: the 6-node element (the figures' runs), the C1
# subdivision element without bending, and with the direct bending K_b = 0.001 and 0.01 (E h a^2;
# rkc steps), on the paper's resolution 96^3 / 10242, to gamma t = 50. lambda = 1, then lambda = 5.
#   bash verification/paper/folds_bending.sh            (LAMBDAS="1 5")
# Table: folds_table.py (inverted outputs, the smallest angle, D and theta, the motion, the wall time).
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
for lam in ${LAMBDAS:-1 5}; do
  LAM=$lam GRID=96 REFINE=4 bash -c 'source "$0/common.sh"; T=50
    run s0.3_G0.2_L${LAM} spheroid_0.3.toml "$T" --set shell.G=0.2 --set flow.lambda=$LAM
    run s0.3_G0.2_L${LAM}_sub spheroid_0.3.toml "$T" --set shell.G=0.2 --set flow.lambda=$LAM \
      --set shell.element="\"subdivision\""
    for kb in 0.001 0.01; do
      run s0.3_G0.2_L${LAM}_subKb$kb spheroid_0.3.toml "$T" --set shell.G=0.2 --set flow.lambda=$LAM \
        --set shell.element="\"subdivision\"" --set shell.bending_modulus=$kb --set time.integrator="\"rkc\""
    done' "$HERE"
done
/usr/bin/python3 "$HERE/folds_table.py"
