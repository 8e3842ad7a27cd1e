#!/usr/bin/env bash
# Builds and runs transfer_loop.cpp against a build of the project (see its header).
#   bash verification/shear/transfer_loop/run.sh [BUILD_DIR] [KERNEL]
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
SRC=$(cd "$HERE/../../.." && pwd)
B=$(cd "${1:-$SRC/build}" && pwd)
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
g++ -O2 -std=c++17 -fopenmp -I"$SRC" -I/usr/include/eigen3 "$HERE/transfer_loop.cpp" "$B/coupling/libcapsflow_coupling.a" \
    "$B/shell/libcapsflow_shell.a" "$B/meshes/libcapsflow_meshes.a" "$B/fluid/libcapsflow_fluid.a" \
    "$B/common/libcapsflow_common.a" -lfftw3_omp -lfftw3 -o "$W/transfer_loop"
"$W/transfer_loop" "${2:-divfree}"
