#!/usr/bin/env bash
# Makes the procedural development and test shapes (docs/objects.md) and a
# scene for each at the default placement, with make-shape and make-scene
# --mesh; and the scenes of the YCB scans (data/objects/ycb/). The lists live in pipelines/objects.mk (DEV_SHAPES, TEST_SHAPES:
# kind-seed names); the outputs are committed:
#   data/objects/dev/KIND-SEED.ply,   data/scenes/dev/KIND-SEED.json
#   data/objects/test/KIND-SEED.ply,  data/scenes/test/KIND-SEED.json
#   data/scenes/ycb/NAME.json (for data/objects/ycb/NAME.obj)
# Same build, same bytes. Usage: scripts/make-dev-objects.sh [BUILD/bin]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/bin}
list() { make -s -f pipelines/objects.mk --no-print-directory print-"$1"; }
for set in dev test; do
  variable=DEV_SHAPES
  [[ ${set} == test ]] && variable=TEST_SHAPES
  mkdir -p "data/objects/${set}" "data/scenes/${set}"
  for name in $(list "${variable}"); do
    kind=${name%-*}
    seed=${name##*-}
    "${bin}/make-shape" "${kind}" --seed "${seed}" -o "data/objects/${set}/${name}.ply"
    "${bin}/make-scene" --mesh "data/objects/${set}/${name}.ply" -o "data/scenes/${set}/${name}.json"
  done
done
mkdir -p data/scenes/ycb
for name in $(list YCB_OBJECTS); do
  name=${name#ycb/}
  "${bin}/make-scene" --mesh "data/objects/ycb/${name}.obj" -o "data/scenes/ycb/${name}.json"
done
