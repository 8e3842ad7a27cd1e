#!/usr/bin/env bash
# Fig. 18: Skalak biconcave disk (35), c11 = 50, lambda = 5, G = 0.2: tumbling; theta(t), area
# and volume change (paper: within 0.8 % and 0.2 %) and a rendered shape sequence.
#   bash verification/paper/fig18.sh          # 64^3, 2562 nodes, t = 40
#   QUICK=1 bash verification/paper/fig18.sh  # 32^3, 642 nodes, t = 3
source "$(dirname "$0")/common.sh"
run bcsk_G0.2_L5 biconcave_skalak.toml "${PAPER_T_END:-$(tq 3 40)}" --set shell.G=0.2 --set time.vtk_every=1
plot fig18
"$PY" "$PAPER/render_shapes.py" "$RES/figures/fig18_shapes.png" --sequence "$RES/runs/bcsk_G0.2_L5_$(tag)" \
  --title "Skalak biconcave disk (C = 50), lambda = 5, G = 0.2"
