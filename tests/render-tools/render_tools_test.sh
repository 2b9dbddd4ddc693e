#!/usr/bin/env bash
# Tool tests of the picture and table tools on a sampled box (sample-surface
# -> extract-faces -> filter-grasps): PNG size, the colours the paper's Fig. 4
# and 5 prescribe (checked in SVG output, whose fills are text), determinism,
# exit status 2 and no output on bad input, make-scene and collect-results.
#   render_tools_test.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
source "${BASH_SOURCE%/*}/../support/check_script.sh"
# has FILE TEXT WHAT
has() { if grep -qF -- "$2" "$1"; then ok "$3"; else fail "$3 ($2 not in $1)"; fi; }
# refuses WHAT OUTPUT COMMAND...: exit status 2, one error line, no output file.
refuses() {
  local what=$1 output=$2
  shift 2
  local status=0
  "$@" 2> err.txt || status=$?
  if [ "$status" != 2 ]; then fail "$what: exit status $status, expected 2"; return; fi
  if [ -e "$output" ]; then fail "$what: left $output behind"; return; fi
  if [ "$(wc -l < err.txt)" != 1 ]; then fail "$what: expected one error line, got: $(cat err.txt)"; return; fi
  ok "$what: exit 2, '$(cat err.txt)'"
}

"$bin/sample-surface" "$source_dir/data/objects/box.off" -o box.ply -n 1200 --seed 5
"$bin/extract-faces" box.ply -o faces.json
"$bin/filter-grasps" faces.json -o grasps.json

# render-cloud: a PNG of the asked size, the same bytes twice.
"$bin/render-cloud" box.ply -o cloud.png --width 640 --height 480
"$bin/render-cloud" box.ply -o cloud2.png --width 640 --height 480
if [ "$(head -c 8 cloud.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; then ok "render-cloud writes a PNG"; else fail "cloud.png is not a PNG"; fi
size=$(od -An -tu1 -j16 -N8 cloud.png | tr -s ' ' | sed 's/^ //')
if [ "$size" = "0 0 2 128 0 0 1 224" ]; then ok "cloud.png is 640 x 480"; else fail "cloud.png IHDR size bytes: $size"; fi
if cmp -s cloud.png cloud2.png; then ok "render-cloud is deterministic"; else fail "two renders of one cloud differ"; fi

# render-grasps candidates: the six rank colours and the black centres.
"$bin/render-grasps" box.ply faces.json grasps.json -o candidates.svg
for rgb in "230,   0,   0" "  0, 180,   0" "  0,   0, 230" "220,   0, 220" "  0, 200, 220" "230, 210,   0"; do
  has candidates.svg "stroke='rgb($rgb)'" "candidates: lines in rank colour rgb($rgb)"
done
centres=$(grep -c "href='#gpPt6'.*color='rgb(  0,   0,   0)'" candidates.svg || true)
if [ "$centres" = 12 ]; then ok "candidates: 12 black face centres (6 pairs)"; else fail "candidates: $centres black centres, expected 12"; fi
"$bin/render-grasps" box.ply faces.json grasps.json -o two.svg --count 2
if grep -qF "stroke='rgb(  0,   0, 230)'" two.svg; then fail "--count 2 still draws rank 3 (blue)"; else ok "--count 2 draws two pairs"; fi

# render-grasps best: purple finger targets, red TCP target.
"$bin/render-grasps" box.ply faces.json grasps.json -o best.svg --show best
has best.svg "rgb(140,   0, 200)" "best: purple finger targets"
has best.svg "rgb(230,   0,   0)" "best: red TCP target"
has best.svg "finger targets (4 fingers)" "best: the 15 cm box face takes all four fingers"

# Bad input: faces of another cloud, an unknown picture type, a missing file.
"$bin/sample-surface" "$source_dir/data/objects/box.off" -o small.ply -n 100 --seed 5
refuses "render-grasps with another cloud" wrong.png "$bin/render-grasps" small.ply faces.json grasps.json -o wrong.png
refuses "render-cloud to .gif" cloud.gif "$bin/render-cloud" box.ply -o cloud.gif
refuses "render-cloud of a missing file" none.png "$bin/render-cloud" missing.ply -o none.png
refuses "render-grasps --show other" other.png "$bin/render-grasps" box.ply faces.json grasps.json -o other.png --show other

# render-scene: the bundled box scene and the sampled cloud moved there.
mkdir -p scene variants/a moved/b
"$bin/make-scene" --base "$source_dir/data/scenes/box.json" -o scene/scene.json --position 0.4 0 0.2
"$bin/render-scene" scene/scene.json box.ply -o scene.png
if [ -s scene.png ]; then ok "render-scene writes a picture"; else fail "render-scene wrote nothing"; fi

# make-scene: position, turn, seed; paths relative to the output; reads back.
"$bin/make-scene" --base "$source_dir/data/scenes/receiver.json" -o variants/a/scene.json \
  --position 0.5 0.1 0.2 --translate 0 0.01 0 --yaw-deg 90 --seed 9
has variants/a/scene.json '"seed": 9' "make-scene sets the seed"
tr -d ' \n' < variants/a/scene.json > compact.json
has compact.json '"position":[0.5,0.11,0.2]' "make-scene places and moves the object"
has compact.json '"quaternion":[0.0,0.0,0.7071067811865475,0.7071067811865476]' "make-scene turns the object 90 degrees about Z"
mesh=$(grep -o '"mesh": "[^"]*"' variants/a/scene.json | cut -d'"' -f4)
# Relative (same top folder) or absolute (another top folder), the written
# path must name the base scene's mesh from the new scene's folder.
case "$mesh" in /*) resolved=$mesh ;; *) resolved=variants/a/$mesh ;; esac
if [ "$(realpath "$resolved")" = "$(realpath "$source_dir/data/objects/receiver.off")" ]; then
  ok "make-scene writes a mesh path that resolves from the new scene's folder ($mesh)"
else
  fail "make-scene wrote $mesh, which does not resolve to the base scene's mesh"
fi
mkdir -p data/objects
cp "$source_dir/data/objects/receiver.off" data/objects/
printf '{"format": "scene", "version": 1, "object": {"mesh": "../objects/receiver.off", "position": [0.4, 0, 0.2]}}\n' > data/local.json
mkdir -p data/scenes
mv data/local.json data/scenes/local.json
"$bin/make-scene" --base data/scenes/local.json -o variants/a/local.json
has variants/a/local.json '"mesh": "../../data/objects/receiver.off"' "make-scene writes a path in the run's tree relative"
cp -r variants/a moved/a
"$bin/make-scene" --base moved/a/scene.json -o moved/b/scene.json && ok "a copied scene folder still reads" || fail "copied scene does not read"
refuses "make-scene with an unknown base" bad.json "$bin/make-scene" --base missing.json -o bad.json

# plot-bars: Fig. 5 colours, error bars, bad column.
printf 'distance_m,affordances,success\n0.30,3,true\n0.40,1,false\n' > bars.csv
"$bin/plot-bars" bars.csv -o bars.svg --x distance_m --y affordances --success success
has bars.svg "rgb( 30,  80, 210)" "plot-bars: blue bar for success"
has bars.svg "rgb(215,  30,  30)" "plot-bars: red bar for failure"
refuses "plot-bars with an unknown column" nope.svg "$bin/plot-bars" bars.csv -o nope.svg --x distance_m --y nonsense

# plot-bars stacked: outcome fractions per bar, the legend named after the
# prefix, the interval drawn; plot-lines: one line per object with error bars.
printf 'object,reason_none,reason_slipped,reason_unreachable,low,high\nbox,3,1,0,0.3,0.95\nsphere,1,1,2,0.05,0.7\n' > outcomes.csv
"$bin/plot-bars" outcomes.csv -o outcomes.svg --x object --stack 'reason_none,reason_*' --normalise --interval low,high
has outcomes.svg "slipped" "plot-bars --stack names a segment by what follows the prefix"
has outcomes.svg "unreachable" "plot-bars --stack takes every column of the prefix"
has outcomes.svg "95 % interval" "plot-bars --interval draws the interval"
has outcomes.svg "rgb( 30,  80, 210)" "plot-bars --stack: the first segment in the success colour"
refuses "plot-bars with --y and --stack" both.svg "$bin/plot-bars" outcomes.csv -o both.svg --x object --y low --stack reason_none
refuses "plot-bars --interval with one column" one.svg "$bin/plot-bars" outcomes.csv -o one.svg --x object --y low --interval low
printf 'object,steps,affordances_mean,affordances_std\nbox,500,1,0.5\nbox,1000,3,1\nsphere,1000,2,0\nsphere,500,0.5,0.5\n' > curve.csv
"$bin/plot-lines" curve.csv -o curve.svg --x steps --y affordances_mean --error affordances_std --series object
has curve.svg "sphere" "plot-lines: one line per object"
has curve.svg "box" "plot-lines: the other object"
refuses "plot-lines with an unknown column" nocurve.svg "$bin/plot-lines" curve.csv -o nocurve.svg --x steps --y nonsense --series object

# render-scene --explore-log: the robot at the log's final joint angles, the
# title naming the step; a log without them is refused.
printf '{"format": "explore-log", "version": 1, "statistics": {"control_steps": 7}, "final_joint_angles": {' > log.json
first=1
for joint in waist shoulder elbow wrist_pitch wrist_roll wrist_yaw thumb_rotation thumb_mcp thumb_ip index_mcp index_pip \
             middle_mcp middle_pip ring_mcp pinkie_mcp; do
  [ $first = 1 ] || printf ', ' >> log.json; first=0; printf '"%s": 0.1' "$joint" >> log.json
done
printf '}}\n' >> log.json
"$bin/render-scene" scene/scene.json box.ply -o run.svg --explore-log log.json
has run.svg "control step 7" "render-scene --explore-log titles the picture with the run's step"
has run.svg "robot" "render-scene --explore-log draws the robot"
echo '{"format": "explore-log", "version": 1, "statistics": {"control_steps": 7}}' > old-log.json
refuses "render-scene with a log without final_joint_angles" old.png "$bin/render-scene" scene/scene.json box.ply -o old.png --explore-log old-log.json

# plot-coverage on a hand-written cloud-report.
cat > report.json <<'JSON'
{"format": "cloud-report", "version": 1, "coverage": {"value": 0.5}, "accuracy": {"mean": 0.0012},
 "normal_error_deg": {"mean": 4.5}, "coverage_curve": [[0, 0.0], [100, 0.25], [200, 0.5]]}
JSON
"$bin/plot-coverage" report.json -o coverage.svg --label sphere
has coverage.svg "sphere" "plot-coverage labels the series"
echo '{"format": "cloud-report", "version": 1, "coverage_curve": []}' > flat.json
refuses "plot-coverage without a curve" flat.svg "$bin/plot-coverage" flat.json -o flat.svg

# collect-results: counts from the run's own files.
mkdir -p run
cp faces.json grasps.json run/
cp report.json run/report.json
echo '{"format": "result", "version": 1, "success": false, "reason": "no_path"}' > run/result.json
printf 'dir\tobject\nrun\tbox\n' > runs.tsv
"$bin/collect-results" runs.tsv -o table.csv --markdown table.md
valid=$(grep -c '"valid": true' grasps.json || true)
row=$(sed -n 2p table.csv)
expected_prefix="run,box,1200,"
case "$row" in
  "$expected_prefix"*",$valid,"*",0.5,1.2,4.5,false,no_path,false,no_path,0,,,,ok") ok "collect-results row: $row" ;;
  *) fail "collect-results row '$row' (expected contacts 1200, affordances $valid, coverage 0.5, false, no_path)" ;;
esac
has table.md "| run | box | 1200 |" "collect-results writes the Markdown table"
# A run whose exploration failed (pipelines/sweep.mk wrote its status): a
# row with empty measurements, success false, and the error.
mkdir -p failed
printf 'failed\nsimulate-explore: error: simulation diverged\n' > failed/status
printf 'dir\tobject\nrun\tbox\nfailed\tbox\n' > two.tsv
"$bin/collect-results" two.tsv -o two.csv
has two.csv 'failed,box,,,,,,,,,false,run_failed,false,run_failed,0,,,,failed: simulate-explore: error: simulation diverged' "collect-results records a failed run"
printf 'dir\tobject\nmissing\tbox\n' > bad.tsv
refuses "collect-results on a run without files" bad.csv "$bin/collect-results" bad.tsv -o bad.csv

finish "all render tool checks passed"
