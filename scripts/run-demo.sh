#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, then runs the whole
# chain on one bundled scene through the make pipeline (pipelines/):
# explore by touch -> faces -> grasp affordances -> execute and lift, plus the
# evaluation against the true mesh and the Fig. 4 pictures.
#   scripts/run-demo.sh [SCENE]   SCENE names data/scenes/SCENE.json (default sphere:
#                                 of the paper's three objects the one whose explored
#                                 cloud gives valid affordances today, so every stage
#                                 runs; receiver and bunny end at no_valid_grasp)
# Outputs go to out/SCENE/; make re-runs only what is missing or out of date.
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-sphere}
[ -f "data/scenes/${scene}.json" ] || { echo "run-demo: no scene data/scenes/${scene}.json" >&2; exit 2; }

./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j2
make -f Makefile.experiments BIN="$PWD/build/bin" \
  "out/${scene}/result.json" "out/${scene}/report.json" "out/${scene}/pictures"

run="out/${scene}"
field() { grep -m1 "\"$2\"" "$1" | sed -e 's/^ *"[^"]*": *//' -e 's/,$//'; }
echo
echo "run-demo: ${scene}"
echo "  contacts:            $(build/bin/inspect "${run}/contacts.ply" -o - | field /dev/stdin points)"
coverage=$(grep -A6 '"coverage": {' "${run}/report.json" | grep -m1 '"value"' | sed -e 's/^ *"value": *//' -e 's/,$//')
echo "  coverage (5 mm):     ${coverage} of the true surface"
echo "  valid affordances:   $(grep -c '"valid": true' "${run}/grasps.json" || true)"
echo "  grasp success:       $(field "${run}/result.json" success) ($(field "${run}/result.json" reason))"
echo "  files:"
ls -1 "${run}" | sed 's/^/    /'
