#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, then runs the whole
# chain on one bundled scene through the make pipeline (pipelines/):
# explore by touch -> faces -> grasp affordances -> execute and lift, plus the
# evaluation against the true mesh, the Fig. 4 pictures and the interactive
# page view.html (docs/viewer.md; its poses come from a second, checked-equal
# run of the exploration and the execution).
#   scripts/run-demo.sh [SCENE [SEED [STEPS]]]
#     SCENE names data/scenes/SCENE.json (default sphere). SEED and STEPS
#     default to a run of that scene that lifts its object (measured over seeds
#     1-8, docs/execution.md §12): sphere seed 8 and receiver seed 2, the
#     paper's 2000 control steps (6 and 2 of 8 seeds lift); bunny seed 7,
#     6000 steps (1 of 8 lifts; after 2000 steps none has a valid
#     affordance); any other scene seed 1, 2000 steps. The grasp is executed
#     with --fallback (the next affordances in rank order when one fails).
# Outputs go to out/SCENE/; make re-runs only what is missing or out of date.
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-sphere}
[ -f "data/scenes/${scene}.json" ] || { echo "run-demo: no scene data/scenes/${scene}.json" >&2; exit 2; }
case "$scene" in
  sphere) default_seed=8 default_steps=2000 ;;
  receiver) default_seed=2 default_steps=2000 ;;
  bunny) default_seed=7 default_steps=6000 ;;
  *) default_seed=1 default_steps=2000 ;;
esac
seed=${2:-$default_seed}
steps=${3:-$default_steps}
[[ "$seed" =~ ^[0-9]+$ ]] || { echo "run-demo: SEED must be a whole number, got '${seed}'" >&2; exit 2; }
[[ "$steps" =~ ^[0-9]+$ ]] || { echo "run-demo: STEPS must be a whole number, got '${steps}'" >&2; exit 2; }

./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j2
make -f Makefile.experiments BIN="$PWD/build/bin" \
  EXPLORE_PARAMS="{\"seed\": ${seed}, \"steps\": ${steps}}" \
  EXECUTE_PARAMS="{\"seed\": ${seed}, \"fallback\": true}" \
  "out/${scene}/result.json" "out/${scene}/report.json" "out/${scene}/pictures" "out/${scene}/view.html"

run="out/${scene}"
field() { grep -m1 "\"$2\"" "$1" | sed -e 's/^ *"[^"]*": *//' -e 's/,$//'; }
# A top-level key of a pretty-printed JSON document (two spaces in): the
# result's attempts hold keys of the same names deeper in.
top_field() { grep -m1 "^  \"$2\":" "$1" | sed -e 's/^ *"[^"]*": *//' -e 's/,$//'; }
echo
echo "run-demo: ${scene}, seed ${seed}, ${steps} control steps"
echo "  contacts:            $(build/bin/inspect "${run}/contacts.ply" -o - | field /dev/stdin points)"
coverage=$(grep -A6 '"coverage": {' "${run}/report.json" | grep -m1 '"value"' | sed -e 's/^ *"value": *//' -e 's/,$//')
echo "  coverage (5 mm):     ${coverage} of the true surface"
echo "  valid affordances:   $(grep -c '"valid": true' "${run}/grasps.json" || true)"
echo "  grasp success:       $(top_field "${run}/result.json" success) (reason: $(top_field "${run}/result.json" reason); object rose $(top_field "${run}/result.json" object_rise) m)"
echo "  interactive view:    ${run}/view.html (open it in a browser; docs/viewer.md)"
echo "  files:"
ls -1 "${run}" | sed 's/^/    /'
