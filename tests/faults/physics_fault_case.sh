#!/usr/bin/env bash
# One physics fault case of tests/faults (registered by CMakeLists.txt as
# faults.<case>; docs/reliability.md, "Physics faults"). The scene, mesh or
# robot of each case is written here, into the case's own folder.
# Usage: physics_fault_case.sh CASE WORK_DIR DATA_DIR SIMULATE_EXPLORE
set -uo pipefail
case_name=$1 work=$2 data=$3 simulate_explore=$4

fail() { echo "FAIL (${case_name}): $*" >&2; exit 1; }

rm -rf "${work}" && mkdir -p "${work}" && cd "${work}" || fail "cannot make ${work}"
[[ -x "${simulate_explore}" ]] || fail "no simulate-explore given"

# scene.json with the given "object" members (mesh path absolute) and optional "robot".
write_scene() {
  local object=$1 robot=${2:-}
  {
    printf '{\n  "format": "scene",\n  "version": 1,\n  "object": {%s}' "${object}"
    [[ -n "${robot}" ]] && printf ',\n  "robot": {%s}' "${robot}"
    printf '\n}\n'
  } > scene.json
}

# Refused input: exit 2, one stderr line naming `file` and matching `pattern`,
# and nothing written but stderr.txt next to the inputs.
expect_refusal() {
  local file=$1 pattern=$2 status
  "${simulate_explore}" scene.json -o out/contacts.ply --log out/log.json --steps 50 2>stderr.txt
  status=$?
  echo "status ${status}, stderr: $(cat stderr.txt)"
  [[ ${status} == 2 ]] || fail "exit status ${status}, expected 2; stderr: $(cat stderr.txt)"
  [[ $(wc -l < stderr.txt) == 1 ]] || fail "stderr is not one line: $(cat stderr.txt)"
  grep -q -- "${file}: " stderr.txt || fail "stderr does not name ${file}: $(cat stderr.txt)"
  grep -q -- "${pattern}" stderr.txt || fail "stderr does not say '${pattern}': $(cat stderr.txt)"
  [[ -z "$(ls -A out)" ]] || fail "output written on failure: $(ls -A out)"
}

# Accepted odd input: exit 0 and no NaN or infinity anywhere in the (ascii) cloud or the log.
expect_sane_run() {
  local status
  "${simulate_explore}" scene.json -o out/contacts.ply --log out/log.json --steps 300 --ascii 2>stderr.txt
  status=$?
  [[ ${status} == 0 ]] || fail "exit status ${status}, expected 0; stderr: $(cat stderr.txt)"
  [[ -s out/contacts.ply && -s out/log.json ]] || fail "no cloud or log written"
  ! grep -qi -E 'nan|inf' out/contacts.ply || fail "NaN or inf in the cloud"
  ! grep -qi -E '\bnan\b|\binf|null' out/log.json || fail "NaN, inf or null in the log"
  local points
  points=$(awk '/^element vertex/ { print $3 }' out/contacts.ply)
  echo "status 0, ${points} contacts in 300 control steps, stderr: '$(cat stderr.txt)'"
}

mkdir out
case "${case_name}" in
  object-intersects-robot)
    # The 4 cm sphere centred on the TCP of the initial configuration, in the palm.
    write_scene "\"mesh\": \"${data}/objects/sphere.off\", \"position\": [0.35, 0.0, 0.55]"
    expect_refusal scene.json "the object intersects the robot at its initial configuration (link "
    ;;

  mesh-100-times-too-large)
    # The sphere read as if in centimetres: r 4 m, around the whole robot.
    write_scene "\"mesh\": \"${data}/objects/sphere.off\", \"position\": [0.40, 0.0, 0.20], \"scale\": 100"
    expect_refusal scene.json "the object encloses the robot at its initial configuration (link base; object 8.00 x 8.00 x 8.00 m"
    ;;

  zero-mass-link | negative-mass-link)
    mass=0
    [[ "${case_name}" == negative-mass-link ]] && mass=-0.02
    sed '/<link name="index_distal">/,/<\/inertial>/ s|<mass value="0.02"/>|<mass value="'"${mass}"'"/>|' \
      "${data}/robots/rm501_frh4.urdf" > robot.urdf
    grep -q "<mass value=\"${mass}\"/>" robot.urdf || fail "could not edit the URDF"
    write_scene "\"mesh\": \"${data}/objects/sphere.off\", \"position\": [0.40, 0.0, 0.20]" "\"urdf\": \"robot.urdf\""
    expect_refusal robot.urdf 'link "index_distal": mass must be positive'
    ;;

  massless-moving-link)
    # No <inertial> at all on a link that a revolute joint moves.
    sed '/<link name="index_distal">/,/<\/inertial>/ { /<inertial>/,/<\/inertial>/d }' \
      "${data}/robots/rm501_frh4.urdf" > robot.urdf
    write_scene "\"mesh\": \"${data}/objects/sphere.off\", \"position\": [0.40, 0.0, 0.20]" "\"urdf\": \"robot.urdf\""
    expect_refusal robot.urdf 'index_distal'
    ;;

  open-mesh)
    # The 5 x 7 x 15 cm box without its top (two triangles): 4 boundary edges.
    { echo OFF; echo "8 10 0"; sed -n '3,10p' "${data}/objects/box.off"; sed -n '11,22p' "${data}/objects/box.off" | sed '3,4d'; } > open_box.off
    write_scene "\"mesh\": \"${work}/open_box.off\", \"position\": [0.40, 0.0, 0.20]"
    expect_sane_run
    ;;

  non-manifold-mesh)
    # The box plus a fin on its top front edge: that edge is used by three triangles.
    { echo OFF; echo "9 13 0"; sed -n '3,10p' "${data}/objects/box.off"; echo "0.0 -0.035 0.11";
      sed -n '11,22p' "${data}/objects/box.off"; echo "3 4 5 8"; } > fin_box.off
    write_scene "\"mesh\": \"${work}/fin_box.off\", \"position\": [0.40, 0.0, 0.20]"
    expect_sane_run
    ;;

  *) fail "unknown case" ;;
esac
echo "ok (${case_name})"
