#!/usr/bin/env bash
# Fig. 17: neo-Hookean biconcave disk, lambda = 10, G = 0.2: tumbling; theta(t) and a rendered
# shape sequence over one flip (VTK snapshots every time unit).
#   bash verification/paper/fig17.sh          # 64^3, 2562 nodes, t = 40
#   QUICK=1 bash verification/paper/fig17.sh  # 32^3, 642 nodes, t = 12
source "$(dirname "$0")/common.sh"
run bc_G0.2_L10 biconcave_nh.toml "${PAPER_T_END:-$(tq 12 40)}" --set shell.G=0.2 --set flow.lambda=10 --set time.vtk_every=1
plot fig17
"$PY" "$PAPER/render_shapes.py" "$RES/figures/fig17_shapes.png" --sequence "$RES/runs/bc_G0.2_L10_$(tag)" \
  --title "neo-Hookean biconcave disk, lambda = 10, G = 0.2"
