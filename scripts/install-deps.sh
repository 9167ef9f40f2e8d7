#!/usr/bin/env bash
# Installs libmatch's build and test dependencies from Debian 12 packages. Idempotent: packages
# already installed are skipped, and apt-get runs only when something is missing.
set -euo pipefail
PACKAGES=(
  cmake g++ make ccache pkg-config clang-format
  libeigen3-dev libceres-dev libsuitesparse-dev libgoogle-glog-dev
  libcgal-dev libgmp-dev libmpfr-dev
  libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libstb-dev libspectra-dev libnanoflann-dev
  python3 python3-matplotlib
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-scipy python3-pytest
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
