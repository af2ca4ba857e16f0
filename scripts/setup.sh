#!/usr/bin/env bash
# Installs the Debian packages sphwave needs (only those missing; quiet when there is nothing to do) and builds
# it in build/. Used by scripts/run.sh and scripts/test.sh; safe to run again.
#   scripts/setup.sh            packages + build
#   SPHWAVE_NO_BUILD=1 scripts/setup.sh   packages only
set -euo pipefail
cd "$(dirname "$0")/.."

pkgs=(build-essential cmake pkg-config petsc-dev libopenmpi-dev openmpi-bin libhdf5-openmpi-dev check
      python3-h5py python3-numpy python3-matplotlib paraview python3-paraview
      slurm-wlm munge)  # slurm-wlm, munge: the cluster test (tests/check_slurm.py) starts a one-node Slurm
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" > /tmp/sphwave-apt.log 2>&1 \
    || { tail -n 30 /tmp/sphwave-apt.log; echo "setup: apt-get install failed (log: /tmp/sphwave-apt.log)"; exit 1; }
fi

[ -n "${SPHWAVE_NO_BUILD:-}" ] && exit 0
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /tmp/sphwave-cmake.log 2>&1 || { cat /tmp/sphwave-cmake.log; exit 1; }
cmake --build build -j"$(nproc)" 2>&1 | grep -E 'warning|error|Error' || true
test -x build/sphwave || { echo "setup: build failed"; cmake --build build 2>&1 | tail -n 40; exit 1; }
