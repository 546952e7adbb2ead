#!/usr/bin/env bash
# Installs the Debian 12 packages csc3d needs; does nothing when they are all present.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libboost-dev libompl-dev libfcl-dev
  libgtest-dev libbenchmark-dev nlohmann-json3-dev libyaml-cpp-dev
  libgeographiclib-dev geographiclib-tools
  gnuplot-nox
  zlib1g libexpat1
  ompl-demos
  python3-dev python3-numpy pybind11-dev python3-pytest python3-matplotlib
)
# JSBSim's standalone executable (the six-degree-of-freedom flights, docs/fly6dof.md) is in
# Debian's flightgear package, whose dependencies are gigabytes of scenery and aircraft: the one
# package is fetched with apt-get download and only usr/games/JSBSim is unpacked from it, to
# JSBSIM_DIR; it needs only zlib and expat.
JSBSIM_DIR=/usr/local/lib/csc3d/jsbsim
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
need_jsbsim=0
[ -x "$JSBSIM_DIR/JSBSim" ] || [ -x /usr/games/JSBSim ] || need_jsbsim=1
[ ${#missing[@]} -eq 0 ] && [ "$need_jsbsim" -eq 0 ] && exit 0
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
updated=0
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  $SUDO apt-get update
  updated=1
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi
if [ "$need_jsbsim" -eq 1 ]; then
  echo "install-deps: unpacking JSBSim from Debian's flightgear package to $JSBSIM_DIR" >&2
  [ "$updated" -eq 1 ] || $SUDO apt-get update
  work=$(mktemp -d)
  (cd "$work" && apt-get download flightgear 2>/dev/null && dpkg-deb -x flightgear_*.deb unpacked)
  $SUDO mkdir -p "$JSBSIM_DIR"
  $SUDO install -m 0755 "$work/unpacked/usr/games/JSBSim" "$JSBSIM_DIR/JSBSim"
  rm -rf "$work"
fi
