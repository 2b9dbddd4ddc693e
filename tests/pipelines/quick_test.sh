#!/usr/bin/env bash
# CI run of `make -f Makefile.experiments quick` with the real tools, in a
# temporary folder, checking that each CSV has the expected rows and each
# plot is a PNG.
#   quick_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
source_dir=$(cd "$1" && pwd)
bin_dir=$(cd "$2" && pwd)
source "${BASH_SOURCE%/*}/../support/check_script.sh"
start=$(date +%s)
if ! make -s -j2 -f "$source_dir/Makefile.experiments" BIN="$bin_dir" quick > make.log 2>&1; then
  echo "FAIL: make quick"; tail -40 make.log; exit 1
fi
echo "make quick took $(( $(date +%s) - start )) s"
recorded=$(ls -d "$source_dir"/data/recorded/*/ 2> /dev/null | wc -l)
# expect FILE ROWS COLUMN...: the CSV has ROWS data rows and these columns.
expect() {
  local file=results/quick/$1 rows=$2
  shift 2
  if [ ! -f "$file" ]; then fail "no $file"; return; fi
  local got=$(( $(wc -l < "$file") - 1 ))
  if [ "$got" != "$rows" ]; then fail "$file has $got rows, expected $rows"; cat "$file"; fi
  local header
  header=$(head -1 "$file")
  for column in "$@"; do
    case ",$header," in *",$column,"*) ;; *) fail "$file has no column $column ($header)" ;; esac
  done
  ok "$file: $got rows"
}
expect fig4.csv 1 object contacts affordances coverage success best_success sensed_success
expect fig5a.csv 2 distance_m seed preset affordances success reason best_success best_reason
expect fig5a-summary.csv 2 distance_m preset runs affordances_mean affordances_std affordances_n \
  best_success_count best_success_n best_success_rate best_success_ci_low best_success_ci_high
expect fig5b.csv 2 yaw_deg seed preset affordances success
expect fig5b-summary.csv 2 yaw_deg preset affordances_mean best_success_rate best_success_ci_high
expect ablation.csv 2 object variant seed coverage affordances
expect ablation-summary.csv 2 object variant runs coverage_mean coverage_std coverage_n affordances_mean
expect success.csv 1 object perturbation seed success
expect success-summary.csv 1 object runs success_rate success_n success_ci_low success_ci_high
expect recorded.csv "$recorded" recorded contacts affordances coverage
expect affordances-vs-steps.csv 2 object steps seed affordances
expect affordances-vs-steps-summary.csv 2 object steps affordances_mean affordances_std affordances_n
expect benchmark.csv 2 object preset perturbation seed best_success best_reason success reason attempts \
  sensed_success sensed_disagrees
expect benchmark-summary.csv 1 object preset runs best_success_count best_success_n best_success_rate \
  best_success_ci_low best_success_ci_high success_rate sensed_disagrees_n
expect benchmark-by-seed.csv 1 object preset seed runs best_success_count best_success_n best_success_rate \
  best_success_ci_low best_success_ci_high
# One row per object, preset and seed: the quick benchmark's box, default, test seed 100.
if grep -q '^box,default,100,' results/quick/benchmark-by-seed.csv; then ok "benchmark-by-seed.csv has a row per seed"
else fail "benchmark-by-seed.csv has no row box,default,100"; cat results/quick/benchmark-by-seed.csv; fi
expect benchmark-ablation.csv 2 object ablation perturbation seed best_success
expect benchmark-ablation-summary.csv 2 object ablation best_success_rate best_success_ci_low
# Every run of the benchmark got to a verdict (no run_failed row).
if grep -q run_failed results/quick/benchmark.csv; then fail "a benchmark run failed"; cat results/quick/benchmark.csv; fi
# The readable Markdown gives k/n = rate [interval].
if grep -qE '[0-9]+/2 = [0-9.]+ \[[0-9.]+, [0-9.]+\]' results/quick/benchmark.md; then ok "benchmark.md gives k/n with its interval"
else fail "benchmark.md has no k/n = rate [low, high]"; cat results/quick/benchmark.md; fi
for png in fig5a.png fig5a-success.png fig5b.png fig5b-success.png ablation.png ablation-affordances.png success.png \
           affordances-vs-steps.png benchmark.png benchmark-ablation.png \
           fig4/sphere/scene.png fig4/sphere/cloud.png fig4/sphere/faces.png fig4/sphere/grasp.png fig4/sphere/coverage.png; do
  if [ "$(head -c 4 "results/quick/$png" 2> /dev/null | tail -c 3)" != PNG ]; then
    fail "results/quick/$png is not a PNG"
  fi
done
finish "quick: all CSVs and plots as expected"
