#!/usr/bin/env bash
# A third grid, 128^3 / 40962 nodes (refine 5), for the cases whose 64^3 and 96^3 runs differ by more
# than their figure's resolution or in regime: b/a = 0.3 at lambda = 1, G = 0.2 (Fig. 13, D +0.045)
# and G = 0.05 (Fig. 14, D +0.016); at lambda = 5 b/a = 0.3 at G = 0.1 and the disk at G = 0.2
# (Fig. 16: a transient half-turn on 64^3 only). Same scenes and settings as the figure scripts, all
# three grids with the current build;
# table: third_grid_table.py (D, theta, the motion by theta and by the axis on the three grids).
#   bash verification/paper/third_grid.sh          # lambda = 1 ~5 min, lambda = 5 ~30 min a run, one core
#   CASES=l1 bash verification/paper/third_grid.sh # only the lambda = 1 pair
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
for gr in ${GRIDS:-64:3 96:4 128:5}; do  # the first two are the figures' runs (skipped when done)
  GRID=${gr%%:*} REFINE=${gr##*:} CASES=${CASES:-all} bash -c 'source "$0/common.sh"; T=50
    run s0.3_G0.2_L1 spheroid_0.3.toml "$T" --set shell.G=0.2
    run s0.3_G0.05_L1 spheroid_0.3.toml "$T" --set shell.G=0.05
    if [ "$CASES" = all ]; then
      run s0.3_G0.1_L5 spheroid_0.3.toml "$T" --set shell.G=0.1 --set flow.lambda=5
      run bc_G0.2_L5 biconcave_nh.toml "$T" --set shell.G=0.2 --set flow.lambda=5
    fi' "$HERE"
done
/usr/bin/python3 "$HERE/third_grid_table.py"
