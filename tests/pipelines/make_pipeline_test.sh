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
            evaluate-cloud render-scene render-cloud render-grasps plot-coverage \
            collect-results plot-bars plot-lines; do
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
# fig4 1 + fig5a 2 + fig5b 2 + ablation 2 + success 1 + affordances-vs-steps 2
# + benchmark 2 + benchmark-ablation 2 (the QUICK_ defaults)
if [ "$explorations" != 14 ]; then
  echo "FAIL: quick ran $explorations explorations, expected 14"; failures=$((failures + 1))
else
  echo "ok: make -j4 quick ran 14 explorations"
fi
for file in fig4.csv fig5a.csv fig5a.png fig5a-success.png fig5b.csv fig5b.png ablation.csv ablation.png success.csv \
            success.png recorded.csv affordances-vs-steps.csv affordances-vs-steps.png benchmark.csv benchmark.png \
            benchmark-by-seed.csv benchmark-by-seed.md \
            benchmark-ablation.csv benchmark-ablation.png; do
  [ -f "$work/results/quick/$file" ] || { echo "FAIL: quick did not write results/quick/$file"; failures=$((failures + 1)); }
done
# check WHAT FILE PATTERN: FILE holds a line matching PATTERN (grep -E).
check() {
  if grep -qE -- "$3" "$work/$2" 2> /dev/null; then echo "ok: $1"; else
    echo "FAIL: $1 ($3 not in $2:)"; cat "$work/$2" 2>&1; failures=$((failures + 1)); fi
}
check "fig5a manifest: distance, test seed, preset" results/quick/fig5a/runs.tsv $'^results/quick/fig5a/d0.35/s100/default\t0.35\t100\tdefault$'
check "fig5a scene arguments" results/quick/fig5a/d0.45/s100/explore/scene.args '--position 0.45 0 0.20 --seed 100'
check "ablation explore params" results/quick/ablation/sphere/neither/s100/explore.params.json '"no-gap-sources": true'
check "fig4 runs on the first test seed" results/quick/fig4/sphere/explore.params.json '"seed": 100'
check "affordances-vs-steps explores each step count" results/quick/affordances-vs-steps/box/n200/s100/explore.params.json '"steps": 200'
check "benchmark placements from the test set" results/quick/benchmark/box/s100-t1/explore/scene.args '--translate 0.02 0 0 --yaw-deg 30 --seed 100'
check "benchmark executes the best candidate with retries counted apart" results/quick/benchmark/box/s100-t1/default/execute.params.json '"fallback": true'
check "benchmark manifest" results/quick/benchmark/runs.tsv $'^results/quick/benchmark/box/s100-t0/default\tbox\tdefault\tt0\t100$'
check "benchmark ablation row flags" results/quick/benchmark-ablation/box/no-gap-sources/s100-t0/explore.params.json '"no-gap-sources": true'
check "benchmark ablation uses the default preset and retries" results/quick/benchmark-ablation/box/full/s100-t0/execute.params.json '"fallback": true'
run_make "" -- -j4 quick

# A failing run is a result of its sweep, not the end of it: the sweep's
# table is still written, and the run's status says what failed.
rm -rf "$work/results/quick/fig5b"
: > "$TG_LAUNCH_LOG"
(cd "$work" && TG_FAKE_FAIL=yaw90/s100/explore/contacts make -s -j4 -f Makefile.experiments BIN="$work/bin" LAUNCH="$here/log-launch.sh" \
  quick-fig5b > make.out 2>&1) || { echo "FAIL: make quick-fig5b with a failing run failed:"; cat "$work/make.out"; failures=$((failures + 1)); }
failed_run=$work/results/quick/fig5b/yaw90/s100/default/status
if grep -q '^failed' "$failed_run" && grep -q 'simulation diverged' "$failed_run" && \
   grep -q '^failed' "$work/results/quick/fig5b/yaw90/s100/explore/status" && \
   grep -q '^ok' "$work/results/quick/fig5b/yaw0/s100/default/status"; then
  echo "ok: a failed exploration is recorded in its run's status, the other run is ok"
else
  echo "FAIL: statuses: $(cat "$work"/results/quick/fig5b/*/s100/*/status 2>&1 | tr '\n' ' ')"; failures=$((failures + 1))
fi
[ "$(grep -c '^collect-results' "$work/results/quick/fig5b.csv" 2> /dev/null)" = 1 ] && echo "ok: the sweep's table is still made" || {
  echo "FAIL: no fig5b table after a failed run"; failures=$((failures + 1)); }

# Presets share one exploration: two presets, two execute-grasp per
# exploration; an executor without --preset (the fake) gets "preset" only
# for presets other than its default.
rm -rf "$work/results/quick/fig5a"
: > "$TG_LAUNCH_LOG"
(cd "$work" && make -s -j4 -f Makefile.experiments BIN="$work/bin" LAUNCH="$here/log-launch.sh" \
  QUICK_PRESETS='paper default' quick-fig5a > make.out 2>&1) || { echo "FAIL: quick-fig5a with two presets:"; cat "$work/make.out"; failures=$((failures + 1)); }
explorations=$(grep -c '^simulate-explore ' "$TG_LAUNCH_LOG" || true)
executions=$(grep -c '^execute-grasp ' "$TG_LAUNCH_LOG" || true)
if [ "$explorations" = 2 ] && [ "$executions" = 4 ]; then echo "ok: two presets share each exploration (2 explorations, 4 executions)"
else echo "FAIL: two presets: $explorations explorations, $executions executions (expected 2, 4)"; failures=$((failures + 1)); fi
check "the paper preset is passed on" results/quick/fig5a/d0.35/s100/paper/execute.params.json '"preset": "paper"'
if grep -q preset "$work/results/quick/fig5a/d0.35/s100/default/execute.params.json"; then
  echo "FAIL: the default preset passed to an executor without --preset"; failures=$((failures + 1))
else echo "ok: an executor without --preset runs its default without the key"; fi
check "the paper preset's affordances come from the paper's planner" results/quick/fig5a/d0.35/s100/paper/grasps.params.json '"preset": "paper"'
check "the default preset's planner keeps its own params" results/quick/fig5a/d0.35/s100/default/grasps.params.json '^{}$'

# The development split: its own seeds and placements, its own results folder.
(cd "$work" && make -n -f Makefile.experiments BIN="$work/bin" SPLIT=dev results/dev/quick/benchmark/runs.tsv > make.out 2>&1 && \
  make -s -f Makefile.experiments BIN="$work/bin" SPLIT=dev results/dev/quick/benchmark/runs.tsv >> make.out 2>&1) || {
  echo "FAIL: SPLIT=dev"; cat "$work/make.out"; failures=$((failures + 1)); }
(cd "$work" && make -s -f Makefile.experiments BIN="$work/bin" dev-quick-benchmark > make.out 2>&1) || {
  echo "FAIL: make dev-quick-benchmark"; cat "$work/make.out"; failures=$((failures + 1)); }
check "dev-TARGET runs TARGET on the development split" results/dev/quick/benchmark/box/s1-d1/default/execute.params.json '"seed": 1'
check "SPLIT=dev uses development seeds and placements" results/dev/quick/benchmark/runs.tsv $'^results/dev/quick/benchmark/box/s1-d0/default\tbox\tdefault\td0\t1$'
# Seeds from 1000 up, or outside the two sets, stop make before any run.
for bad in "SEEDS=1000" "FIG4_SEED=0" "SPLIT=final"; do
  if (cd "$work" && make -n -f Makefile.experiments BIN="$work/bin" "$bad" quick > make.out 2>&1); then
    echo "FAIL: make accepted $bad"; failures=$((failures + 1))
  else echo "ok: make refuses $bad: $(grep -m1 -o 'must.*' "$work/make.out")"; fi
done

[ "$failures" = 0 ] && echo "all pipeline checks passed"
exit $((failures > 0))
