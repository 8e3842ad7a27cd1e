#!/usr/bin/env bash
# Fig. 9: b/a = 0.9, lambda = 1 at small G: swinging (G >= 0.01) and tumbling (G = 0.005), run
# for several tumbling periods.
#   bash verification/paper/fig09.sh          # 64^3, 2562 nodes, t = 100
#   QUICK=1 bash verification/paper/fig09.sh  # 32^3, 642 nodes, G = 0.005, t = 20
source "$(dirname "$0")/common.sh"
for G in $(tq "0.005" "0.005 0.01 0.02"); do
  run s0.9_G${G}_L1 spheroid_0.9.toml "$(tq 20 100)" --set shell.G=$G --set time.output_every=0.1
done
plot fig09
