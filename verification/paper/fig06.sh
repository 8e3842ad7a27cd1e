#!/usr/bin/env bash
# Fig. 6: neo-Hookean sphere, lambda = 5, at the five G of Fig. 4, to steady state (lambda = 5
# relaxes slowly: t = 30).
#   bash verification/paper/fig06.sh          # 64^3, 2562 nodes, t = 30
#   QUICK=1 bash verification/paper/fig06.sh  # 32^3, 642 nodes, G = 0.1, t = 4
source "$(dirname "$0")/common.sh"
for G in $(tq "0.1" "0.0125 0.025 0.05 0.1 0.2"); do
  run sph_G${G}_L5 sphere_nh.toml "${PAPER_T_END:-$(tq 4 30)}" --set shell.G=$G --set flow.lambda=5
done
run sph_G0.1_L1 sphere_nh.toml "$(tq 4 16)" --set shell.G=0.1
plot fig06
