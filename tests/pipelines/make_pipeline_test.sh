#!/usr/bin/env bash
# Pipeline tests on a temporary copy of Makefile.experiments + pipelines/,
# with every tool replaced by fake-tool.sh and LAUNCH by log-launch.sh, which
# logs each tool invocation. Asserts which stages run: everything the first
# time, nothing the second, only the dependents of a touched or re-parametrised
# file, no simulation for a recorded cloud, and the same under make -j.
#   make_pipeline_test.sh SOURCE_DIR
set -euo pipefail
source_dir=$(cd "$1" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cp "$source_dir/Makefile.experiments" "$work/"
cp -r "$source_dir/pipelines" "$work/"
mkdir -p "$work/bin" "$work/data/scenes" "$work/data/recorded/demo"
for tool in make-scene simulate-explore triangulate extract-faces filter-grasps execute-grasp \
            evaluate-cloud snapshot-robot render-scene render-cloud render-grasps plot-coverage \
            collect-results plot-bars; do
  ln -s "$here/fake-tool.sh" "$work/bin/$tool"
done
for object in sphere box cylinder receiver bunny; do echo "{}" > "$work/data/scenes/$object.json"; done
echo "{}" > "$work/data/recorded/demo/scene.json"
echo "ply" > "$work/data/recorded/demo/contacts.ply"

export TG_LAUNCH_LOG="$work/launch.log"
failures=0
# run_make EXPECTED_TOOLS... -- MAKE_ARGUMENTS...: runs make, compares the
# sorted list of launched tools with the expected one.
run_make() {
  local expected=()
  while [ "$1" != "--" ]; do expected+=("$1"); shift; done
  shift
  : > "$TG_LAUNCH_LOG"
  (cd "$work" && make -s -f Makefile.experiments BIN="$work/bin" LAUNCH="$here/log-launch.sh" "$@" > make.out 2>&1) || {
    echo "FAIL: make $* failed:"; cat "$work/make.out"; failures=$((failures + 1)); return 0; }
  local got want
  got=$(cut -d' ' -f1 "$TG_LAUNCH_LOG" | sort | tr '\n' ' ')
  want=$(printf '%s\n' "${expected[@]}" | grep -v '^$' | sort | tr '\n' ' ' || true)
  if [ "$got" != "$want" ]; then
    echo "FAIL: make $*"; echo "  expected: $want"; echo "  launched: $got"
    failures=$((failures + 1))
  else
    echo "ok: make $* -> ${want:-nothing}"
  fi
}

target=out/sphere/result.json
run_make make-scene simulate-explore extract-faces filter-grasps execute-grasp -- "$target"
run_make "" -- "$target"
(cd "$work" && make -q -f Makefile.experiments BIN="$work/bin" "$target") || {
  echo "FAIL: make -q says $target is out of date after a full run"; failures=$((failures + 1)); }

# Touching a file in the middle of the chain re-runs only its dependents.
sleep 1; touch "$work/out/sphere/faces.json"
dry=$(cd "$work" && make -n -f Makefile.experiments BIN="$work/bin" "$target")
if echo "$dry" | grep -q simulate-explore || echo "$dry" | grep -q extract-faces || \
   ! echo "$dry" | grep -q filter-grasps; then
  echo "FAIL: make -n after touching faces.json previews:"; echo "$dry"; failures=$((failures + 1))
else
  echo "ok: make -n after touching faces.json previews only its dependents"
fi
run_make filter-grasps execute-grasp -- "$target"
sleep 1; touch "$work/out/sphere/contacts.ply"
run_make extract-faces filter-grasps execute-grasp -- "$target"

# A changed planning parameter re-runs planning from the saved cloud, and a
# changed exploration parameter re-runs everything after the scene.
run_make extract-faces filter-grasps execute-grasp -- "$target" 'FACES_PARAMS={"radius": 0.02}'
run_make "" -- "$target" 'FACES_PARAMS={"radius": 0.02}'
run_make filter-grasps execute-grasp -- "$target" 'FACES_PARAMS={"radius": 0.02}' 'GRASPS_PARAMS={"phi-max": 0.3}'
run_make simulate-explore extract-faces filter-grasps execute-grasp -- "$target" \
  'FACES_PARAMS={"radius": 0.02}' 'GRASPS_PARAMS={"phi-max": 0.3}' 'EXPLORE_PARAMS={"steps": 10}'
grep -q '"radius": 0.02' "$work/out/sphere/faces.params.json" || {
  echo "FAIL: faces.params.json does not hold FACES_PARAMS"; failures=$((failures + 1)); }

# A recorded cloud is planned with no simulation at all.
run_make make-scene extract-faces filter-grasps execute-grasp -- out/recorded/demo/result.json
sleep 1; touch "$work/data/recorded/demo/contacts.ply"
run_make extract-faces filter-grasps execute-grasp -- out/recorded/demo/result.json

# The reduced experiments under make -j: every tool of every run through LAUNCH.
: > "$TG_LAUNCH_LOG"
(cd "$work" && make -s -j4 -f Makefile.experiments BIN="$work/bin" LAUNCH="$here/log-launch.sh" quick > make.out 2>&1) || {
  echo "FAIL: make -j4 quick failed:"; cat "$work/make.out"; failures=$((failures + 1)); }
explorations=$(grep -c '^simulate-explore ' "$TG_LAUNCH_LOG" || true)
# fig4 1 + fig5a 2 + fig5b 2 + ablation 2 + success 1 (the QUICK_ defaults)
if [ "$explorations" != 8 ]; then
  echo "FAIL: quick ran $explorations explorations, expected 8"; failures=$((failures + 1))
else
  echo "ok: make -j4 quick ran 8 explorations"
fi
for file in fig4.csv fig5a.csv fig5a.png fig5b.csv fig5b.png ablation.csv ablation.png success.csv success.png recorded.csv; do
  [ -f "$work/results/quick/$file" ] || { echo "FAIL: quick did not write results/quick/$file"; failures=$((failures + 1)); }
done
grep -q $'^results/quick/fig5a/d0.35\t0.35$' "$work/results/quick/fig5a/runs.tsv" || {
  echo "FAIL: fig5a manifest:"; cat "$work/results/quick/fig5a/runs.tsv"; failures=$((failures + 1)); }
grep -q -- '--position 0.45 0 0.20' "$work/results/quick/fig5a/d0.45/scene.args" || {
  echo "FAIL: fig5a scene arguments"; failures=$((failures + 1)); }
grep -q '"no-gap-sources": true' "$work/results/quick/ablation/sphere/neither/s1/explore.params.json" || {
  echo "FAIL: ablation explore params:"; cat "$work/results/quick/ablation/sphere/neither/s1/explore.params.json"; failures=$((failures + 1)); }
run_make "" -- -j4 quick

# A failing run is a result of its sweep, not the end of it: the sweep's
# table is still written, and the run's status says what failed.
rm -rf "$work/results/quick/fig5b"
: > "$TG_LAUNCH_LOG"
(cd "$work" && TG_FAKE_FAIL=yaw90/contacts make -s -j4 -f Makefile.experiments BIN="$work/bin" LAUNCH="$here/log-launch.sh" \
  quick-fig5b > make.out 2>&1) || { echo "FAIL: make quick-fig5b with a failing run failed:"; cat "$work/make.out"; failures=$((failures + 1)); }
if grep -q '^failed' "$work/results/quick/fig5b/yaw90/status" && grep -q 'simulation diverged' "$work/results/quick/fig5b/yaw90/status" && \
   grep -q '^ok' "$work/results/quick/fig5b/yaw0/status"; then
  echo "ok: a failed exploration is recorded in its run's status, the other run is ok"
else
  echo "FAIL: statuses: $(cat "$work"/results/quick/fig5b/*/status 2>&1 | tr '\n' ' ')"; failures=$((failures + 1))
fi
[ "$(grep -c '^collect-results' "$work/results/quick/fig5b.csv" 2> /dev/null)" = 1 ] && echo "ok: the sweep's table is still made" || {
  echo "FAIL: no fig5b table after a failed run"; failures=$((failures + 1)); }

[ "$failures" = 0 ] && echo "all pipeline checks passed"
exit $((failures > 0))
