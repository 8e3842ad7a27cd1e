#!/usr/bin/env bash
# Fig. 5: neo-Hookean sphere, lambda = 0.2, at the five G of Fig. 4, to steady state.
#   bash verification/paper/fig05.sh          # 64^3, 2562 nodes, t = 16
#   QUICK=1 bash verification/paper/fig05.sh  # 32^3, 642 nodes, G = 0.1, t = 4
source "$(dirname "$0")/common.sh"
for G in $(tq "0.1" "0.0125 0.025 0.05 0.1 0.2"); do
  run sph_G${G}_L0.2 sphere_nh.toml "$(tq 4 16)" --set shell.G=$G --set flow.lambda=0.2
done
run sph_G0.1_L1 sphere_nh.toml "$(tq 4 16)" --set shell.G=0.1  # the lambda = 1 baseline drawn for comparison
plot fig05
