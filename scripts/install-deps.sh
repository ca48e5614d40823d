#!/usr/bin/env bash
# Installs the Debian bookworm packages the build, the tests and the main job need.
# Idempotent: when every package is already installed it returns at once without apt-get.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  paraview paraview-dev python3-paraview python3-matplotlib
  libeigen3-dev libgtest-dev libbenchmark-dev
  qtbase5-dev qttools5-dev libqt5svg5-dev qtxmlpatterns5-dev-tools libqt5opengl5-dev
  libopenmpi-dev libhdf5-openmpi-dev libnetcdf-dev
  openmpi-bin  # mpiexec, for the MPI tests (libopenmpi-dev pulls it in today; named, as the tests need it)
  python3-dev libutfcpp-dev liblz4-dev libdouble-conversion-dev
  libglew-dev libtiff-dev libx11-dev libxt-dev
  xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}) and not root; install them or rerun as root" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
