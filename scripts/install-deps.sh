#!/usr/bin/env bash
# Installs exactly the Debian 12 packages tpfit needs. Idempotent: when every
# package is present it only runs dpkg-query and exits (well under a second).
set -euo pipefail

PACKAGES=(
  # build
  cmake g++ make pkg-config
  # optimisation: Ceres 2.1 with SuiteSparse, Eigen, gflags, glog
  libceres-dev libsuitesparse-dev libeigen3-dev libgflags-dev libgoogle-glog-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # OpenCASCADE 7.6 baselines (its CMake files name libtbb.so, hence libtbb-dev)
  libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev libtbb-dev
  # experiment configs
  libyaml-cpp-dev
  # figures (Debian's own /usr/bin/python3)
  python3-matplotlib
  # independent G-code interpreter used as a test oracle (rs274)
  linuxcnc-uspace
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
