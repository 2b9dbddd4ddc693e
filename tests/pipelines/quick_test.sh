#!/usr/bin/env bash
# CI run of `make -f Makefile.experiments quick` with the real tools, in a
# temporary folder, checking that each CSV has the expected rows and each
# plot is a PNG.
#   quick_test.sh SOURCE_DIR BIN_DIR
set -euo pipefail
source_dir=$(cd "$1" && pwd)
bin_dir=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
start=$(date +%s)
if ! make -s -j2 -f "$source_dir/Makefile.experiments" BIN="$bin_dir" quick > make.log 2>&1; then
  echo "FAIL: make quick"; tail -40 make.log; exit 1
fi
echo "make quick took $(( $(date +%s) - start )) s"
failures=0
recorded=$(ls -d "$source_dir"/data/recorded/*/ 2> /dev/null | wc -l)
# expect FILE ROWS COLUMN...: the CSV has ROWS data rows and these columns.
expect() {
  local file=results/quick/$1 rows=$2
  shift 2
  if [ ! -f "$file" ]; then echo "FAIL: no $file"; failures=$((failures + 1)); return; fi
  local got=$(( $(wc -l < "$file") - 1 ))
  if [ "$got" != "$rows" ]; then echo "FAIL: $file has $got rows, expected $rows"; cat "$file"; failures=$((failures + 1)); fi
  local header
  header=$(head -1 "$file")
  for column in "$@"; do
    case ",$header," in *",$column,"*) ;; *) echo "FAIL: $file has no column $column ($header)"; failures=$((failures + 1)) ;; esac
  done
  echo "ok: $file: $got rows"
}
expect fig4.csv 1 object contacts affordances coverage success
expect fig5a.csv 2 distance_m affordances success reason
expect fig5b.csv 2 yaw_deg affordances success
expect ablation.csv 2 object variant seed coverage affordances
expect ablation-summary.csv 2 object variant runs coverage_mean affordances_mean
expect success.csv 1 object perturbation seed success
expect success-summary.csv 1 object runs success_rate
expect recorded.csv "$recorded" recorded contacts affordances coverage
for png in fig5a.png fig5b.png ablation.png ablation-affordances.png success.png \
           fig4/sphere/scene.png fig4/sphere/cloud.png fig4/sphere/faces.png fig4/sphere/grasp.png fig4/sphere/coverage.png; do
  if [ "$(head -c 4 "results/quick/$png" 2> /dev/null | tail -c 3)" != PNG ]; then
    echo "FAIL: results/quick/$png is not a PNG"; failures=$((failures + 1))
  fi
done
[ "$failures" = 0 ] && echo "quick: all CSVs and plots as expected"
exit $((failures > 0))
