#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main demo.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
echo "== csc3d solve: reference case A =="
build/bin/csc3d solve --start 0,0,100,1,0,0 --goal 600,300,250,0,1,0
echo
echo "== demo 01: variable against fixed radius =="
build/bin/demo_01_variable_vs_fixed_radius
