#!/usr/bin/env bash
# Installs the Debian 12 packages capsflow needs (only the missing ones), then configures and
# builds into ${BUILD_DIR:-build}. Safe to run again: it does only what is left to do.
#   bash scripts/bootstrap.sh            # Release build in ./build
#   BUILD_DIR=build-asan CMAKE_ARGS=-DCAPSFLOW_SANITIZE=ON bash scripts/bootstrap.sh
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake pkg-config libeigen3-dev libsuitesparse-dev libfftw3-dev
          gmsh libgmsh-dev doctest-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
          liblapack-dev libopenblas0-pthread libhdf5-dev python3 python3-dev python3-numpy python3-scipy
          python3-matplotlib python3-meshio python3-vtk9 python3-h5py pybind11-dev
          libopenmpi-dev openmpi-bin libfftw3-mpi-dev)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "bootstrap: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

BUILD_DIR=${BUILD_DIR:-build}
# shellcheck disable=SC2086
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-Release} ${CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
