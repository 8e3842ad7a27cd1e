#!/usr/bin/env bash
# Fig. 14: as Fig. 13 at G = 0.05 (buckling: compressive tensions). The b/a = 0.3 and disk runs
# keep VTK snapshots every 5 time units for the shapes of Fig. 15.
#   bash verification/paper/fig14.sh          # 64^3, 2562 nodes, t = 50
#   QUICK=1 bash verification/paper/fig14.sh  # 32^3, 642 nodes, the disk, t = 5
source "$(dirname "$0")/common.sh"
T=$(tq 5 50)
[ "$QUICK" = 1 ] || run s0.9_G0.05_L1 spheroid_0.9.toml "$T" --set shell.G=0.05
[ "$QUICK" = 1 ] || run s0.5_G0.05_L1 spheroid_0.5.toml "$T" --set shell.G=0.05
[ "$QUICK" = 1 ] || run s0.3_G0.05_L1 spheroid_0.3.toml "$T" --set shell.G=0.05 --set time.vtk_every=5
run bc_G0.05_L1 biconcave_nh.toml "$T" --set shell.G=0.05 --set time.vtk_every=5
plot fig14
