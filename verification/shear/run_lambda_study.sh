#!/usr/bin/env bash
# Viscosity-ratio study (paper Figs. 5-6): the neo-Hookean sphere at G = 0.05, 0.1, 0.2 and
# lambda = 0.2, 5 on 32^3 / 642 nodes to t = 6 (lambda = 1 from run_sphere_validation.sh);
# table and figure: verification/results/shear/lambda_study.{txt,csv,png}.
set -euo pipefail
cd "$(dirname "$0")/../.."
CF=${1:-build/apps/capsflow}
R=verification/results/shear
for L in 0.2 5; do
  for G in 0.05 0.1 0.2; do
    "$CF" shear apps/scenes/sphere_nh_G0.1.toml --set shell.G=$G --set flow.lambda=$L --set time.t_end=6 \
      --set time.vtk_every=0 --out "$R/lambda${L}_g${G}_n32" -q --no-plot | tee "$R/lambda${L}_g${G}_n32.txt"
  done
done
/usr/bin/python3 verification/plots/plot_lambda.py "$R" 32 | tee "$R/lambda_study.txt"
