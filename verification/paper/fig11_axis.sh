#!/usr/bin/env bash
# Fig. 11 by the axis criterion (paperlib.classify_axis: the span of the distinct principal axis's
# angle over a window) beside the theta criterion (paperlib.classify), on two grids and two windows,
# t = 100: the critical G with an uncertainty that covers the criterion and the grid. The runs are
# shared by the searches (a G run once is classified by every criterion).
#   bash verification/paper/fig11_axis.sh                 # lambda = 1, 32^3 / 642 and 64^3 / 2562 (~10 min)
#   LAMBDA=10 bash verification/paper/fig11_axis.sh       # lambda = 10 (tolerance 2.5e-4; ~30 min)
#   GRIDS="32:2" bash verification/paper/fig11_axis.sh
# Records: $RES/figures/bisection_L<lambda>_<tag>_t100{,_axis20,_axis60}.json; table: fig11_axis_table.py.
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
export LAMBDA=${LAMBDA:-1}
[ "$LAMBDA" = 1 ] && TOL=${L1_TOL:-1e-4} || TOL=${L10_TOL:-2.5e-4}
export TOL
for gr in ${GRIDS:-32:2 64:3}; do
  for crit in "axis 20" "axis 60" "theta 20"; do
    set -- $crit
    CRITERION=$1 AXIS_T1=$2 GRID=${gr%%:*} REFINE=${gr##*:} PAPER_T_END=100 \
      bash -c 'source "$0/common.sh"; T=100
        while G=$("$PY" "$PAPER/transition_bisect.py" "$LAMBDA" 0.005 0.01 "$TOL" "$T" _t100); do
          run s0.9_G${G}_L${LAMBDA} spheroid_0.9.toml "$T" --set shell.G="$G" --set flow.lambda="$LAMBDA" --set time.output_every=0.1
        done' "$HERE" || true
  done
done
/usr/bin/python3 "$HERE/fig11_axis_table.py" "$LAMBDA"
