#!/usr/bin/env bash
# Installs the Debian 12 packages csc3d needs; does nothing when they are all present.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libboost-dev libompl-dev libfcl-dev
  libgtest-dev libbenchmark-dev nlohmann-json3-dev libyaml-cpp-dev
  libgeographiclib-dev geographiclib-tools
  gnuplot-nox
  ompl-demos
  python3-dev python3-numpy pybind11-dev python3-pytest python3-matplotlib
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "install-deps: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
