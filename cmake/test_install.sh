#!/usr/bin/env bash
# ctest "install_consumer": installs the build tree into a scratch prefix and builds + runs
# examples/shell_consumer against it with find_package(capsflow).
set -euo pipefail
build=$1 src=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
cmake -S "$src/examples/shell_consumer" -B "$scratch/consumer" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$scratch/consumer" -j2 >/dev/null
"$scratch/consumer/shell_consumer"
