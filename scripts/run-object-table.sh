#!/usr/bin/env bash
# Explores, plans and executes every object of a list end to end with the
# default settings (one run seed, 2000 control steps) and prints one table:
# contacts, coverage, valid affordances, outcome. docs/objects.md.
#   scripts/run-object-table.sh [LIST [SEED [STEPS]]]
# LIST is a variable of pipelines/objects.mk (default "YCB_OBJECTS DEV_OBJECTS");
# runs go to out/<scene>/ through Makefile.experiments (make -j2).
set -euo pipefail
cd "$(dirname "$0")/.."
lists=${1:-"YCB_OBJECTS DEV_OBJECTS"}
seed=${2:-1}
steps=${3:-2000}
scenes=()
for list in ${lists}; do
  scenes+=($(make -s -f pipelines/objects.mk --no-print-directory "print-${list}"))
done
mkdir -p out
targets=()
for scene in "${scenes[@]}"; do targets+=("out/${scene}/result.json" "out/${scene}/report.json"); done
make -k -j"${JOBS:-2}" -f Makefile.experiments BIN="$PWD/build/bin" \
  EXPLORE_PARAMS="{\"seed\": ${seed}, \"steps\": ${steps}}" EXECUTE_PARAMS="{\"seed\": ${seed}}" \
  "${targets[@]}" > out/object-table.log 2>&1 || true
python3 - "${seed}" "${steps}" "${scenes[@]}" <<'PY'
import json, os, sys
seed, steps, scenes = sys.argv[1], sys.argv[2], sys.argv[3:]
def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None
def points(path):
    try:
        with open(path, "rb") as f:
            for line in f:
                if line.startswith(b"element vertex"):
                    return int(line.split()[2])
    except OSError:
        pass
    return None
print(f"run seed {seed}, {steps} control steps, default settings")
print("| scene | contacts | coverage | valid affordances | success | reason | sensed success |")
print("|---|---|---|---|---|---|---|")
lifted = 0
for scene in scenes:
    run = os.path.join("out", scene)
    report, grasps, result = load(f"{run}/report.json"), load(f"{run}/grasps.json"), load(f"{run}/result.json")
    coverage = report["coverage"]["value"] if report and "coverage" in report else None
    valid = grasps.get("valid_count") if grasps else None
    success = result.get("success") if result else None
    lifted += success is True
    fmt = lambda v, f="{}": "-" if v is None else f.format(v)
    print(f"| {scene} | {fmt(points(run + '/contacts.ply'))} | {fmt(coverage, '{:.3f}')} | {fmt(valid)} | "
          f"{fmt(success)} | {fmt(result.get('reason') if result else None)} | "
          f"{fmt(result.get('sensed_success') if result else None)} |")
print(f"lifted: {lifted} of {len(scenes)}")
PY
