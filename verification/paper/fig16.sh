#!/usr/bin/env bash
# Fig. 16: theta(t) of the four shapes at lambda = 5, (a) G = 0.2 and (b) G = 0.1, to t = 50.
#   bash verification/paper/fig16.sh          # 64^3, 2562 nodes, t = 50
#   PAPER_T_END=30 bash verification/paper/fig16.sh  # shortened
#   QUICK=1 bash verification/paper/fig16.sh  # 32^3, 642 nodes, the disk at G = 0.2, t = 6
source "$(dirname "$0")/common.sh"
T=${PAPER_T_END:-$(tq 6 50)}
for G in $(tq "0.2" "0.2 0.1"); do
  [ "$QUICK" = 1 ] || run s0.9_G${G}_L5 spheroid_0.9.toml "$T" --set shell.G=$G --set flow.lambda=5
  [ "$QUICK" = 1 ] || run s0.5_G${G}_L5 spheroid_0.5.toml "$T" --set shell.G=$G --set flow.lambda=5
  [ "$QUICK" = 1 ] || run s0.3_G${G}_L5 spheroid_0.3.toml "$T" --set shell.G=$G --set flow.lambda=5
  run bc_G${G}_L5 biconcave_nh.toml "$T" --set shell.G=$G --set flow.lambda=5
done
plot fig16
