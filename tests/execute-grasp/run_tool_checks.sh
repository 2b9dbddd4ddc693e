#!/usr/bin/env bash
# Checks of the execute-grasp tool on the box scene, in a fresh folder:
#  1. a bad input (missing grasps file) exits 2 and leaves no output;
#  2. a grasps file with no valid affordance gives reason no_valid_grasp, exit 0;
#  3. two runs with one seed and --no-timings write identical bytes, and the
#     result is a `result` document with a planned path;
#  4. --preset paper sets the options not given, explicit ones win, and an
#     unknown preset exits 2 without output;
#  5. a --path-limit-margin that closes an arm joint's range exits 2 without
#     output, naming the option.
# Usage: run_tool_checks.sh BIN_DIR DATA_DIR WORK_DIR
set -euo pipefail
bin=$1 data=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$bin/sample-surface" "$data/objects/box.off" -o box_mesh_frame.ply -n 1500 --seed 17
# The scene puts the box at (0.4, 0, 0.2): move the samples there.
python3 - <<'PY'
import struct
data = open("box_mesh_frame.ply", "rb").read()
end = data.index(b"end_header\n") + len(b"end_header\n")
header = data[:end].decode()
assert "binary_little_endian" in header, header
props = [l.split()[-1] for l in header.splitlines() if l.startswith("property")]
count = int([l for l in header.splitlines() if l.startswith("element vertex")][0].split()[-1])
assert props[:6] == ["x", "y", "z", "nx", "ny", "nz"] and len(props) == 6, props
out = bytearray(data[:end])
for i in range(count):
    x, y, z, nx, ny, nz = struct.unpack_from("<6f", data, end + 24 * i)
    out += struct.pack("<6f", x + 0.4, y, z + 0.2, nx, ny, nz)
open("contacts.ply", "wb").write(bytes(out))
PY
"$bin/extract-faces" contacts.ply -o faces.json
"$bin/filter-grasps" faces.json -o grasps.json

set +e
"$bin/execute-grasp" "$data/scenes/box.json" contacts.ply missing.json -o bad.json 2> bad.err
status=$?
set -e
[ "$status" -eq 2 ] || fail "missing input: exit $status, expected 2"
[ ! -e bad.json ] || fail "missing input left an output file"
grep -q "missing.json" bad.err || fail "the error line does not name the file: $(cat bad.err)"

python3 - <<'PY'
import json
g = json.load(open("grasps.json"))
for a in g["affordances"]:
    a["valid"] = False
    a["grasp"] = None
json.dump(g, open("none.json", "w"))
PY
"$bin/execute-grasp" "$data/scenes/box.json" contacts.ply none.json -o none_result.json --no-timings \
  || fail "no valid grasp: non-zero exit"
python3 -c "
import json, sys
r = json.load(open('none_result.json'))
assert r['format'] == 'result' and r['version'] == 1, r['format']
assert r['reason'] == 'no_valid_grasp' and r['success'] is False and r['attempts'] == [], r['reason']
" || fail "no valid grasp: wrong result"

"$bin/execute-grasp" "$data/scenes/box.json" contacts.ply grasps.json -o a.json --seed 3 --no-timings \
  || fail "run 1 exited non-zero"
"$bin/execute-grasp" "$data/scenes/box.json" contacts.ply grasps.json -o b.json --seed 3 --no-timings \
  || fail "run 2 exited non-zero"
cmp -s a.json b.json || fail "two runs with one seed differ"
python3 -c "
import json
r = json.load(open('a.json'))
a = r['attempts'][r['chosen_attempt']]
assert a['plan'] is not None and a['plan']['status'] == 'solved', a['reason']
assert len(a['plan']['path']) >= 2
assert len(a['trajectory']['rows']) == a['control_steps'] > 0
assert 'timings' not in r
" || fail "result of the box run incomplete"
# --preset paper sets the paper's values for the options not given; an
# explicit option (command line or --params) keeps its value; both the
# resolved options and the recorded tool options show what was used.
echo '{"preset": "paper", "swap-thumb": true}' > paper.params.json
"$bin/execute-grasp" "$data/scenes/box.json" contacts.ply grasps.json -o paper.json --seed 3 --no-timings \
  --params paper.params.json --opposed-targets true --lift-height 0 --hold-time 0 --record-trajectory false \
  || fail "paper preset run exited non-zero"
python3 -c "
import json
r = json.load(open('paper.json'))
o, t = r['options'], r['tool_options']
assert r['preset'] == o['preset'] == t['preset'] == 'paper', r['preset']
assert o['opposed_targets'] is True and t['opposed-targets'] is True, 'the explicit option was overridden'
assert o['swap_thumb'] is True and t['swap-thumb'] is True, 'the --params option was overridden'
assert o['align_pinch'] is False and t['align-pinch'] is False, 'the preset did not set align_pinch'
assert o['plan_approach'] is False and t['plan-approach'] is False, 'the preset did not set plan_approach'
assert o['off_face_angle'] > 3.14 and o['max_roll'] == 0.0 and o['squeeze_thumb'] is False
assert isinstance(r['sensed_success'], bool) and isinstance(r['sensed_reason'], str)
assert r['verdict_disagreements'] == sum(a['success'] != a['sensed_success'] for a in r['attempts'])
" || fail "paper preset: wrong options"
set +e
"$bin/execute-grasp" "$data/scenes/box.json" contacts.ply grasps.json -o bad_preset.json --preset fancy 2> bad_preset.err
status=$?
set -e
[ "$status" -eq 2 ] || fail "unknown preset: exit $status, expected 2"
[ ! -e bad_preset.json ] || fail "unknown preset left an output file"
# A path margin that closes an arm joint's range: exit 2, named by its
# option, no output.
set +e
"$bin/execute-grasp" "$data/scenes/box.json" contacts.ply grasps.json -o bad_margin.json --path-limit-margin 2 \
  2> bad_margin.err
status=$?
set -e
[ "$status" -eq 2 ] || fail "closing path margin: exit $status, expected 2"
[ ! -e bad_margin.json ] || fail "closing path margin left an output file"
grep -q -- "--path-limit-margin: 2 rad on both sides closes the range of arm joint" bad_margin.err \
  || fail "the error line does not name the option: $(cat bad_margin.err)"
echo "execute-grasp tool checks: 1 passed, 0 failed"
