#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine for rollsim: installs the Debian packages it needs (only those
# missing), then configures and builds into build/. Safe to run again; it only does what is missing.
#   tools/setup.sh [--peers]   --peers also installs LIGGGHTS and LAMMPS for side-by-side benchmarks
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config python3
  libbullet-dev libeigen3-dev libassimp-dev libhdf5-dev libgtest-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev libboost-math-dev libspdlog-dev libfmt-dev nlohmann-json3-dev hdf5-tools slurm-wlm munge
  librsvg2-bin python3-h5py)
if [[ "${1:-}" == "--peers" ]]; then packages+=(liggghts lammps openmpi-bin); fi

tools/install_packages.sh "${packages[@]}"

jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > build.configure.log 2>&1 || { cat build.configure.log; exit 1; }
cmake --build build -j "$jobs"
