#!/usr/bin/env bash
# Fig. 13: b/a = 0.9, 0.5, 0.3 spheroids and the biconcave disk (74), theta0 = pi/4, lambda = 1,
# G = 0.2, to t = 50 (longer than the paper's runs).
#   bash verification/paper/fig13.sh          # 64^3, 2562 nodes, t = 50
#   QUICK=1 bash verification/paper/fig13.sh  # 32^3, 642 nodes, b/a = 0.5 and the disk, t = 6
source "$(dirname "$0")/common.sh"
T=$(tq 6 50)
[ "$QUICK" = 1 ] || run s0.9_G0.2_L1 spheroid_0.9.toml "$T" --set shell.G=0.2
run s0.5_G0.2_L1 spheroid_0.5.toml "$T" --set shell.G=0.2
[ "$QUICK" = 1 ] || run s0.3_G0.2_L1 spheroid_0.3.toml "$T" --set shell.G=0.2
run bc_G0.2_L1 biconcave_nh.toml "$T" --set shell.G=0.2
plot fig13
