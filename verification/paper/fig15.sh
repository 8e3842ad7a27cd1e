#!/usr/bin/env bash
# Fig. 15: shapes of the b/a = 0.3 spheroid and the biconcave disk at t = 5 and 20 (and 50, our
# longer run), lambda = 1, G = 0.05; fig15.png plain, fig15_tension.png coloured by the smaller
# principal tension (compression < 0),
# rendered from the VTK snapshots of the Fig. 14 runs (render_shapes.py, matplotlib 3-D).
#   bash verification/paper/fig15.sh          # needs fig14.sh's runs
#   QUICK=1 bash verification/paper/fig15.sh  # the disk at t = 5
source "$(dirname "$0")/common.sh"
bash "$PAPER/fig14.sh" >/dev/null
if [ "$QUICK" = 1 ]; then
  "$PY" "$PAPER/render_shapes.py" "$RES/figures/fig15.png" --cols 1 --title "biconcave, G = 0.05 (quick)" \
    "$RES/runs/bc_G0.05_L1_$(tag)@5=biconcave, t = 5"
else
  for o in "" --tension; do
  "$PY" "$PAPER/render_shapes.py" "$RES/figures/fig15${o:+_tension}.png" $o --cols 3 \
    "$RES/runs/s0.3_G0.05_L1_$(tag)@5=(a) b/a = 0.3, t = 5" "$RES/runs/s0.3_G0.05_L1_$(tag)@20=(b) b/a = 0.3, t = 20" \
    "$RES/runs/s0.3_G0.05_L1_$(tag)@50=b/a = 0.3, t = 50" \
    "$RES/runs/bc_G0.05_L1_$(tag)@5=(c) biconcave, t = 5" "$RES/runs/bc_G0.05_L1_$(tag)@20=(d) biconcave, t = 20" \
    "$RES/runs/bc_G0.05_L1_$(tag)@50=biconcave, t = 50"
  done
fi
