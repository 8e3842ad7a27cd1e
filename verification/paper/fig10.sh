#!/usr/bin/env bash
# Fig. 10: b/a = 0.9, theta0 = pi/4, lambda = 10: less deformation, larger oscillation, tumbling
# at small G and swinging as G is raised; to t = 100 (several tumbling periods). G = 0.005 added
# to the scan because on 32^3 / 642 lambda = 10 still swings at G = 0.01 (Fig. 11 bisection).
#   bash verification/paper/fig10.sh          # 64^3, 2562 nodes, t = 100
#   PAPER_T_END=50 bash verification/paper/fig10.sh  # shortened (the end time is not in the run name:
#                                             # a later, longer call resumes the runs)
#   QUICK=1 bash verification/paper/fig10.sh  # 32^3, 642 nodes, G = 0.1, t = 5 (against lambda = 1)
source "$(dirname "$0")/common.sh"
for G in $(tq "0.1" "0.005 0.01 0.02 0.05 0.1 0.2"); do
  run s0.9_G${G}_L10 spheroid_0.9.toml "${PAPER_T_END:-$(tq 5 100)}" --set shell.G=$G --set flow.lambda=10 --set time.output_every=0.1
done
[ "$QUICK" = 1 ] && run s0.9_G0.1_L1 spheroid_0.9.toml 5 --set shell.G=0.1 --set time.output_every=0.1
plot fig10
