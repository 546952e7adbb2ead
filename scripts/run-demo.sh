#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main demo: one CSC solve, the variable against
# the fixed radius, then the tour mission (every fallback: another variant, a wider turn, the
# planner, a pair closer than 4 rv) planned with the plane-dependent radii and with the fixed
# radius rv, the tables and the comparison printed and the picture drawn (default
# docs/images/mission_tour.png).
#
#   scripts/run-demo.sh [PICTURE.png]
set -euo pipefail
cd "$(dirname "$0")/.."
picture="${1:-docs/images/mission_tour.png}"
scripts/install-deps.sh
scripts/build.sh
echo "== csc3d solve: reference case A =="
build/bin/csc3d solve --start 0,0,100,1,0,0 --goal 600,300,250,0,1,0
echo
echo "== demo 01: variable against fixed radius =="
build/bin/demo_01_variable_vs_fixed_radius
echo
echo "== csc3d plan: the tour mission, variable against fixed radius =="
mkdir -p "$(dirname "$picture")"
status=0
build/bin/csc3d plan demos/missions/tour.yaml --compare --plot "$picture" || status=$?
if [ "$status" -eq 0 ]; then
  echo
  echo "picture: $picture"
fi
exit "$status"
