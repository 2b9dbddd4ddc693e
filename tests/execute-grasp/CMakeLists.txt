# Tool checks of execute-grasp (exit status, no output on failure,
# no_valid_grasp, determinism); the inputs are made by the planning tools.
add_test(NAME execute-grasp.tool-checks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_tool_checks.sh ${PROJECT_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/data ${PROJECT_BINARY_DIR}/tests/execute-grasp/work)
set_tests_properties(execute-grasp.tool-checks PROPERTIES LABELS "tool" TIMEOUT 300)

# Golden files: the box scene with a cloud sampled from its mesh (sample-surface
# data/objects/box.off -n 1500 --seed 17 --scene data/scenes/box.json) and the
# grasps filter-grasps finds on it (extract-faces, filter-grasps defaults). The
# best affordance lifts the box by the full 10 cm; with friction 0 (the same
# scene with physics.friction 0) it slips. The whole result is compared,
# trajectory included: the simulation is deterministic for a seed, so any
# change of the physics or the controller shows here. Each test also checks
# the outcome its name claims on the result itself (EXPECT): lifted means
# success and the object risen by at least half the 10 cm lift, slipped means
# the ground-truth reason slipped.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)
set(execute_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(execute_compare --tolerance-relative 1e-6 --tolerance-absolute 1e-9)
set(lifts EXPECT "result.json /success == true" "result.json /object_rise > 0.05")
set(slips EXPECT "result.json /success == false" "result.json /reason == slipped")
touchgrasp_golden_test(NAME execute-grasp.box-lifts
  COMMAND execute-grasp ${PROJECT_SOURCE_DIR}/data/scenes/box.json ${execute_data}/box-contacts.ply
          ${execute_data}/box.grasps.json -o result.json --seed 3 --no-timings
  OUTPUT result.json GOLDEN golden/box-lifts.result.json COMPARE_ARGS ${execute_compare} ${lifts})
touchgrasp_golden_test(NAME execute-grasp.box-friction-0-slips
  COMMAND execute-grasp ${execute_data}/box-friction0.json ${execute_data}/box-contacts.ply
          ${execute_data}/box.grasps.json -o result.json --seed 3 --no-timings
  OUTPUT result.json GOLDEN golden/box-friction-0-slips.result.json COMPARE_ARGS ${execute_compare} ${slips})

# An explored receiver (simulate-explore data/scenes/receiver.json --seed 2,
# the paper's 2000 control steps; extract-faces, filter-grasps defaults). The
# best affordance lifts it: the index first touches the receiver's top, not
# its side face, and is opened (--off-face-angle 1). With that check off the
# index presses down on the top, the grasp turns the receiver out of the hand
# at the release and it falls (docs/execution.md §12). Both at the grasp
# depth of that finding, 1.5 cm (the default is 3.5 cm since §16), and with
# its squeeze bounded per world axis (--axial-squeeze false; the default
# since §24, with which this receiver slips either way).
touchgrasp_golden_test(NAME execute-grasp.receiver-explored-lifts
  COMMAND execute-grasp ${PROJECT_SOURCE_DIR}/data/scenes/receiver.json ${execute_data}/receiver-explored.ply
          ${execute_data}/receiver-explored.grasps.json -o result.json --seed 2 --no-timings --grasp-depth 0.015
          --axial-squeeze false
  OUTPUT result.json GOLDEN golden/receiver-explored-lifts.result.json COMPARE_ARGS ${execute_compare} ${lifts})
touchgrasp_golden_test(NAME execute-grasp.receiver-explored-index-on-top-slips
  COMMAND execute-grasp ${PROJECT_SOURCE_DIR}/data/scenes/receiver.json ${execute_data}/receiver-explored.ply
          ${execute_data}/receiver-explored.grasps.json -o result.json --seed 2 --no-timings --grasp-depth 0.015
          --axial-squeeze false --off-face-angle 3.14159265
  OUTPUT result.json GOLDEN golden/receiver-explored-index-on-top-slips.result.json COMPARE_ARGS ${execute_compare} ${slips})

# An explored sphere (development seed 1, moved and turned: make-scene --base
# data/scenes/sphere.json --translate 0.015 -0.005 0 --yaw-deg -20 --seed 1;
# simulate-explore --max-steps 4000 --until-affordances 3; extract-faces,
# filter-grasps defaults). The arm's controller moves its joints
# continuously: along the approach paths of the best candidates the wrist
# reaches its limits (pitch -2.0, yaw 1.5 rad), and with the path checked as
# the arm follows it (--path-continuous, docs/execution.md §25) those
# candidates are passed over as unreachable before anything moves; the
# preview's second feasible candidate (rank 14) lifts the sphere. Checked as
# the IK with random restarts checks it, the path of rank 5 passes, and the
# arm stalls on it (approach_blocked; --preview 0, that candidate itself).
touchgrasp_golden_test(NAME execute-grasp.sphere-wrist-limit-passed-over-lifts
  COMMAND execute-grasp ${execute_data}/sphere-d2.json ${execute_data}/sphere-d2-explored.ply
          ${execute_data}/sphere-d2-explored.grasps.json -o result.json --seed 1 --no-timings
  OUTPUT result.json GOLDEN golden/sphere-wrist-limit-passed-over-lifts.result.json COMPARE_ARGS ${execute_compare}
  ${lifts} "result.json /skipped/5/rank == 5" "result.json /skipped/5/reason == unreachable"
  "result.json /attempts/0/affordance/rank > 5")
touchgrasp_golden_test(NAME execute-grasp.sphere-wrist-limit-restarts-stall
  COMMAND execute-grasp ${execute_data}/sphere-d2.json ${execute_data}/sphere-d2-explored.ply
          ${execute_data}/sphere-d2-explored.grasps.json -o result.json --seed 1 --no-timings
          --path-continuous false --preview 0
  OUTPUT result.json GOLDEN golden/sphere-wrist-limit-restarts-stall.result.json COMPARE_ARGS ${execute_compare}
  EXPECT "result.json /success == false" "result.json /attempts/0/affordance/rank == 5"
  "result.json /attempts/0/reason == approach_blocked")

# An explored prism (development shape data/objects/dev/prism-1.ply, seed 1,
# placement d1: make-scene --translate -0.015 0.005 0 --yaw-deg 20 --seed 1;
# simulate-explore, the paper's 2000 control steps; extract-faces,
# filter-grasps defaults). The executed candidate (rank 2, the only feasible
# one the preview tries) pinches the prism vertically; the index first
# touches off its face and is opened, leaving thumb and middle. With the
# squeeze re-aimed onto the middle's target (--reaim-pinch, the default since
# docs/execution.md §26) the two push along one line and the prism is
# lifted; aimed at the centre of both fingers' targets, 1.1 cm beside the
# middle, it slips out at the release.
touchgrasp_golden_test(NAME execute-grasp.prism-index-off-face-reaimed-lifts
  COMMAND execute-grasp ${execute_data}/prism1-d1.json ${execute_data}/prism1-d1-explored.ply
          ${execute_data}/prism1-d1-explored.grasps.json -o result.json --seed 1 --no-timings
  OUTPUT result.json GOLDEN golden/prism-index-off-face-reaimed-lifts.result.json COMPARE_ARGS ${execute_compare}
  ${lifts} "result.json /attempts/0/fingers_off_face/0 == index" "result.json /attempts/0/affordance/rank == 2")
touchgrasp_golden_test(NAME execute-grasp.prism-index-off-face-not-reaimed-slips
  COMMAND execute-grasp ${execute_data}/prism1-d1.json ${execute_data}/prism1-d1-explored.ply
          ${execute_data}/prism1-d1-explored.grasps.json -o result.json --seed 1 --no-timings --reaim-pinch false
  OUTPUT result.json GOLDEN golden/prism-index-off-face-not-reaimed-slips.result.json COMPARE_ARGS ${execute_compare}
  ${slips} "result.json /attempts/0/fingers_off_face/0 == index" "result.json /attempts/0/affordance/rank == 2")

# An explored bunny (development seed 1, turned 12 degrees: make-scene --base
# data/scenes/bunny.json --yaw-deg 12 --seed 1; simulate-explore, the paper's
# 2000 control steps; extract-faces, filter-grasps defaults). With the
# defaults the preview finds that its best affordance slips out of the
# model in all three trials and that the second lifts it in two of three,
# and the second lifts the bunny. The two findings of docs/execution.md §16
# and §17 below were made with the squeeze bounded per world axis
# (--axial-squeeze false, the default before §24): there the best
# affordance, an antipodal pair across its body, lifts the bunny at the
# grasp depth of 3.5 cm, and 2 cm shallower the same grasp squeezes it out
# of the hand at the release (with the axial squeeze it holds there too).
touchgrasp_golden_test(NAME execute-grasp.bunny-explored-lifts
  COMMAND execute-grasp ${execute_data}/bunny-yaw12.json ${execute_data}/bunny-explored.ply
          ${execute_data}/bunny-explored.grasps.json -o result.json --seed 1 --no-timings
  OUTPUT result.json GOLDEN golden/bunny-explored-lifts.result.json COMPARE_ARGS ${execute_compare} ${lifts})
# The same run with its preview's trials simulated two at a time in child
# processes (--preview-jobs 2) writes the same document, compared with the
# same golden file; only the recorded option differs.
touchgrasp_golden_test(NAME execute-grasp.bunny-explored-lifts-two-preview-jobs
  COMMAND execute-grasp ${execute_data}/bunny-yaw12.json ${execute_data}/bunny-explored.ply
          ${execute_data}/bunny-explored.grasps.json -o result.json --seed 1 --no-timings --preview-jobs 2
  OUTPUT result.json GOLDEN golden/bunny-explored-lifts.result.json
  COMPARE_ARGS ${execute_compare} --ignore /tool_options/preview-jobs ${lifts})
# (--preview 0: the same grasp, the best candidate, not the one the preview
# would choose instead.)
touchgrasp_golden_test(NAME execute-grasp.bunny-explored-shallow-slips
  COMMAND execute-grasp ${execute_data}/bunny-yaw12.json ${execute_data}/bunny-explored.ply
          ${execute_data}/bunny-explored.grasps.json -o result.json --seed 1 --no-timings --grasp-depth 0.015
          --preview 0 --axial-squeeze false
  OUTPUT result.json GOLDEN golden/bunny-explored-shallow-slips.result.json COMPARE_ARGS ${execute_compare} ${slips})
# The preview (default 3) at that depth: the best candidate slips out of the
# robot's model of the bunny (its triangulated cloud) too, the second lifts
# it, so the second is executed, and it lifts the bunny.
touchgrasp_golden_test(NAME execute-grasp.bunny-explored-shallow-preview-lifts
  COMMAND execute-grasp ${execute_data}/bunny-yaw12.json ${execute_data}/bunny-explored.ply
          ${execute_data}/bunny-explored.grasps.json -o result.json --seed 1 --no-timings --grasp-depth 0.015
          --axial-squeeze false
  OUTPUT result.json GOLDEN golden/bunny-explored-shallow-preview-lifts.result.json COMPARE_ARGS ${execute_compare}
  ${lifts} "result.json /previews/0/lifted == false" "result.json /previews/1/lifted == true"
  "result.json /affordance/rank == 1")

# The paper's executor (--preset paper: no planner, the TCP at its target,
# thumb and fingers at the face centres, closed by their joints) on the same
# box: it reaches the box and closes thumb and middle, and the released box
# falls out of the hand.
touchgrasp_golden_test(NAME execute-grasp.box-paper-preset-slips
  COMMAND execute-grasp ${PROJECT_SOURCE_DIR}/data/scenes/box.json ${execute_data}/box-contacts.ply
          ${execute_data}/box.grasps.json -o result.json --seed 3 --no-timings --preset paper
  OUTPUT result.json GOLDEN golden/box-paper-preset-slips.result.json COMPARE_ARGS ${execute_compare} ${slips})

# Each golden that names an outcome (-lifts, -slips) shows it: checked on the
# golden file from its recorded trajectory, independently of its verdicts.
foreach(case box-lifts box-friction-0-slips receiver-explored-lifts receiver-explored-index-on-top-slips
             bunny-explored-lifts bunny-explored-shallow-slips bunny-explored-shallow-preview-lifts
             box-paper-preset-slips prism-index-off-face-reaimed-lifts prism-index-off-face-not-reaimed-slips)
  string(REGEX MATCH "(lifts|slips)$" outcome ${case})
  add_test(NAME execute-grasp.${case}.outcome
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_outcome.py ${CMAKE_CURRENT_SOURCE_DIR}/golden/${case}.result.json
            ${outcome})
  set_tests_properties(execute-grasp.${case}.outcome PROPERTIES LABELS "golden")
endforeach()
