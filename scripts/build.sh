#!/usr/bin/env bash
# Configures and builds csc3d in ./build (CMakePresets.json's "release"). Extra arguments go to
# cmake's configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
"$(dirname "$0")"/install-deps.sh
cmake --preset release "$@" >/dev/null
cmake --build build -j"$(nproc)"
