#!/usr/bin/env bash
# Fig. 15's wrinkles against the shell mesh, with bending: the b/a = 0.3 spheroid and the biconcave
# disk at G = 0.05, lambda = 1 (the Fig. 14 runs) on the paper's fluid grid 96^3 with two shell meshes
# (refine 3 = 2562 and refine 4 = 10242 nodes), for
#   - the 6-node element, bending by the thickness h = 0.02 a (the paper's shell; Fig. 14's runs),
#   - the C1 subdivision element with the same bending set directly, K_b = h^2/9 = 4.44e-5 E h a^2,
#   - the subdivision element with larger moduli, K_b = 2e-4 and 1e-3 (stiffer membranes,
#     whose wrinkle wavelength must grow as K_b^(1/4) if it is the physics that sets it).
# VTK snapshots at gamma t = 5, 10, 15, 20; analysed by wrinkle_spectrum.py (spherical-harmonic
# spectrum of the surface, the wrinkle band's degree on each mesh).
#   bash verification/paper/fig15_wrinkles.sh            # ~20 min on one core
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
for r in 3 4; do
  GRID=96 REFINE=$r bash -c 'source "$0/common.sh"; T=20
    for s in "s0.3 spheroid_0.3.toml" "bc biconcave_nh.toml"; do
      set -- $s
      [ "$REFINE" = 4 ] || run $1_G0.05_L1 $2 50 --set shell.G=0.05 --set time.vtk_every=5
      for kb in 4.44e-5 2e-4 0.001; do
        run $1_G0.05_L1_subKb$kb $2 "$T" --set shell.G=0.05 --set time.vtk_every=5 \
          --set shell.element="\"subdivision\"" --set shell.bending_modulus=$kb --set time.integrator="\"rkc\""
      done
    done' "$HERE"
done
/usr/bin/python3 "$HERE/wrinkle_spectrum.py"
# the b/a = 0.3 spheroid at gamma t = 20 for every bending and both meshes,
# shading only (the subdivision snapshots carry no tension field)
R=${PAPER_OUT:-${VERIFICATION_OUT:-$HERE/../../out/verification}/paper}
panels=()
for r in 3 4; do
  for kb in "" subKb4.44e-5 subKb2e-4 subKb0.001; do
    lab=${kb:-6-node, by thickness}; lab=${lab/subKb/subdivision, K_b = }
    panels+=("$R/runs/s0.3_G0.05_L1${kb:+_$kb}_n96r$r@20=$lab, refine $r")
  done
done
/usr/bin/python3 "$HERE/render_shapes.py" "$R/figures/fig15_wrinkles_shapes.png" --cols 4 \
  --title "b/a = 0.3, G = 0.05, λ = 1, γ̇t = 20, 96³: refine 3 (top) and 4 (bottom)" "${panels[@]}"
