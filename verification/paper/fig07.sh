#!/usr/bin/env bash
# Fig. 7: Skalak sphere (35), C = c11 = 1, 10, 50, lambda = 1: steady D and theta against G.
# G is the paper's (72); for this law Gs = E h / 2, so Ca_BB = mu gamma a / Gs = 2 G.
#   bash verification/paper/fig07.sh          # 64^3, 2562 nodes, t = 12
#   QUICK=1 bash verification/paper/fig07.sh  # 32^3, 642 nodes, C = 1, 10 at G = 0.1, t = 3
source "$(dirname "$0")/common.sh"
for C in $(tq "1 10" "1 10 50"); do
  for G in $(tq "0.1" "0.0125 0.025 0.05 0.1 0.2"); do
    # the stiffest case (C = 50, G = 0.0125) is stiffness-limited with the explicit rule (dt ~ 1e-3):
    # the implicit midpoint (JFNK, adaptive) was 1.45x faster there (64^3, 1 time unit: 36 s vs 52 s)
    imp=()
    [ "$C" = 50 ] && [ "$G" = 0.0125 ] && imp=(--set time.integrator='"jfnk"')
    run sphsk_C${C}_G${G} sphere_skalak.toml "${PAPER_T_END:-$(tq 3 12)}" --set shell.G=$G --set shell.c11=$C "${imp[@]}"
  done
done
plot fig07
