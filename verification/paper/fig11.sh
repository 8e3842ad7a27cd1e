#!/usr/bin/env bash
# Fig. 11: the tumbling -> swinging transition of the b/a = 0.9 spheroid (theta0 = pi/4): the
# critical G by bisection (transition_bisect.py; criterion: tumbling if theta crosses -pi/2, mod pi, after
# gamma t = 20 up to T_END) at lambda = 1 (the paper brackets it by 0.0072 and 0.0074) and, in the
# full study, lambda = 10. Run it once per grid for the grid dependence:
#   bash verification/paper/fig11.sh                   # 64^3 / 2562 nodes, t = 100
#   GRID=32 REFINE=2 bash verification/paper/fig11.sh  # the second grid
#   QUICK=1 bash verification/paper/fig11.sh           # 32^3 / 642, lambda = 1, t = 60, tol 1e-3
# PAPER_T_END (default 100; its record is then figures/bisection_L<lambda>_<tag>_t<T>.json) and
# L1_TOL (default 1e-4) change the lambda = 1 search, e.g.
#   LAMBDAS=1 PAPER_T_END=60 L1_TOL=2.5e-4 bash verification/paper/fig11.sh
# LAMBDAS (default "1 10") selects the viscosity ratios; the lambda = 10 bracket (L10_LO, L10_HI)
# defaults to [0.005, 0.01]: the Fig. 10 scan (64^3) and the 32^3 search tumble at 0.005 and swing
# at 0.01 ([0.01, 0.2], the first default, swings at both ends).
source "$(dirname "$0")/common.sh"
T=${PAPER_T_END:-$(tq 60 100)}
bis() {
  local lam=$1 lo=$2 hi=$3 tol=$4 G
  while G=$("$PY" "$PAPER/transition_bisect.py" "$lam" "$lo" "$hi" "$tol" "$T" "${PAPER_T_END:+_t$T}"); do
    run s0.9_G${G}_L${lam} spheroid_0.9.toml "$T" --set shell.G="$G" --set flow.lambda="$lam" --set time.output_every=0.1
  done
}
for lam in $(tq 1 "${LAMBDAS:-1 10}"); do
  case $lam in
    1) bis 1 0.005 0.01 "${L1_TOL:-$(tq 1e-3 1e-4)}" ;;
    10) bis 10 "${L10_LO:-0.005}" "${L10_HI:-0.01}" "${L10_TOL:-2.5e-4}" ;;
  esac
done
plot fig11
plot fig12
