#!/usr/bin/env bash
# Fig. 16's disk (the biconcave neo-Hookean disk at lambda = 5, G = 0.2 and 0.1, t = 50) with outputs
# every 0.05 (a flip resolved), classified by the theta criterion, by the tracked principal axis and
# by the material measure (fig16_disk_table.py): is its half-turn at G = 0.2 a turn of the shape?
#   bash verification/paper/fig16_disk.sh                 # 64^3, 2562 nodes
#   GRID=96 REFINE=4 bash verification/paper/fig16_disk.sh   # the paper's 96^3, 10242 nodes
# Runs: $RES/runs/bc_G<G>_L5_dt05_<tag>; table: $RES/figures/fig16_disk_<tag>.{txt,csv,json}.
source "$(dirname "$0")/common.sh"
T=${PAPER_T_END:-50}
for G in ${DISK_G:-0.2 0.1}; do
  run bc_G${G}_L5_dt05 biconcave_nh.toml "$T" --set shell.G=$G --set flow.lambda=5 --set time.output_every=0.05
done
"$PY" "$PAPER/fig16_disk_table.py" "$(tag)"
