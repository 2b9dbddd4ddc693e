#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, then runs the whole
# chain on one bundled scene through the make pipeline (pipelines/):
# explore by touch -> faces -> grasp affordances -> execute and lift, plus the
# evaluation against the true mesh, the Fig. 4 pictures and the interactive
# page view.html (docs/viewer.md; its poses come from a second, checked-equal
# run of the exploration and the execution).
#   scripts/run-demo.sh [SCENE [SEED [STEPS]]]
#     SCENE names data/scenes/SCENE.json (default sphere). SEED defaults to
#     100, the first test seed (docs/evaluation.md): a seed nobody picked for
#     its outcome, the same for every scene. STEPS defaults to the paper's
#     2000 control steps. Default settings everywhere (the realistic sensor
#     model, the default executor preset); the best affordance only, no
#     --fallback (set FALLBACK=true to retry on a sensed failure).
# Outputs go to out/SCENE/; make re-runs only what is missing or out of date.
# The summary gives the robot's own verdict (sensed_success) next to the
# true one (success, from the object's pose, which the robot never sees).
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-sphere}
[ -f "data/scenes/${scene}.json" ] || { echo "run-demo: no scene data/scenes/${scene}.json" >&2; exit 2; }
seed=${2:-100}
steps=${3:-2000}
fallback=${FALLBACK:-false}
[[ "$seed" =~ ^[0-9]+$ ]] || { echo "run-demo: SEED must be a whole number, got '${seed}'" >&2; exit 2; }
[[ "$steps" =~ ^[0-9]+$ ]] || { echo "run-demo: STEPS must be a whole number, got '${steps}'" >&2; exit 2; }
[[ "$fallback" =~ ^(true|false)$ ]] || { echo "run-demo: FALLBACK must be true or false, got '${fallback}'" >&2; exit 2; }

./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j2
make -f Makefile.experiments BIN="$PWD/build/bin" \
  EXPLORE_PARAMS="{\"seed\": ${seed}, \"steps\": ${steps}}" \
  EXECUTE_PARAMS="{\"seed\": ${seed}, \"fallback\": ${fallback}}" \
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
# A field the result may not have (an executor before the sensed verdict).
maybe_field() { local value; value=$(top_field "$1" "$2" || true); echo "${value:-not reported}"; }
result="${run}/result.json"
echo "  sensed verdict:      $(maybe_field "$result" sensed_success) (reason: $(maybe_field "$result" sensed_reason)): what the robot concludes from its sensors"
echo "  true verdict:        $(top_field "$result" success) (reason: $(top_field "$result" reason); object rose $(top_field "$result" object_rise) m): from the object's true pose"
echo "  files:"
ls -1 "${run}" | sed 's/^/    /'
[ -f "${run}/view.html" ] && echo "  viewer:              ${run}/view.html (open in a browser)"
exit 0
