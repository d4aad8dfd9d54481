#!/usr/bin/env bash
# Installs celkit's Debian 12 packages (if any is missing), then configures and builds celkit
# in build/ (Release, with tests and benchmarks). Run as root on a fresh machine; safe to rerun.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ ninja-build pkg-config
  libopencv-dev libsvm-dev libeigen3-dev libopenimageio-dev openimageio-tools
  libopenvdb-dev libboost-iostreams-dev libtbb-dev libcgal-dev libpotrace-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libexpat1-dev
  clang libclang-rt-14-dev
  slurm-wlm munge
)
. scripts/install-missing.sh
install_missing setup "${packages[@]}"

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCELKIT_BUILD_TESTS=ON -DCELKIT_BUILD_BENCH=ON
cmake --build build -j"$(nproc)"
