# simulate-explore: a short exploration of the bundled sphere against its
# golden cloud and log, determinism, the out-of-reach ending, bad input.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)
set(scenes ${PROJECT_SOURCE_DIR}/data/scenes)
# The log holds wall-clock timings: not compared. Everything else (counts,
# sources, reconfigurations, options, the scene's resolved paths) is. Physics
# is deterministic on one build; 1e-6 m absorbs float32 rounding.
set(log_ignores --ignore /timing)
touchgrasp_golden_test(NAME simulate-explore.sphere-300
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --log explore-log.json --steps 300 --seed 1
          --log-interval 50 --gap-interval 50
  OUTPUT contacts.ply explore-log.json
  GOLDEN golden/sphere-300.contacts.ply golden/sphere-300.explore-log.json
  COMPARE_ARGS --tolerance-position 1e-6 ${log_ignores})
# --ideal-sensing: the old exact contacts (the golden is main's sphere-300
# cloud of before the tactile sensor model, 6f3a9c6), for ablation.
touchgrasp_golden_test(NAME simulate-explore.sphere-300-ideal-sensing
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --steps 300 --seed 1
          --log-interval 50 --gap-interval 50 --ideal-sensing
  OUTPUT contacts.ply
  GOLDEN golden/sphere-300-ideal.contacts.ply
  COMPARE_ARGS --tolerance-position 1e-6)
# The adaptive budget (--max-steps, one valid affordance wanted): after 200
# steps the default planner finds none on the sphere's cloud, after 300 it
# finds some, so the run stops at 300. Its cloud is then the 300-step run's (the golden above),
# byte for byte, and its cloud after --steps the 200-step run's (the golden
# made by a plain `--steps 200` run of the same options).
touchgrasp_golden_test(NAME simulate-explore.adaptive-budget-stops-when-enough
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --log explore-log.json --steps 200 --seed 1
          --log-interval 50 --gap-interval 50 --max-steps 1000 --check-interval 100 --until-affordances 1
          --output-at-steps at-steps.ply
  OUTPUT contacts.ply at-steps.ply
  GOLDEN golden/sphere-300.contacts.ply golden/sphere-200.contacts.ply
  COMPARE_ARGS --tolerance-position 1e-6
  EXPECT "explore-log.json /statistics/control_steps == 300" "explore-log.json /budget_checks/0/step == 200"
         "explore-log.json /budget_checks/0/enough == false" "explore-log.json /budget_checks/1/enough == true")
# A field that runs dry (eight goals on a box half again as large as the
# estimate, no gap sources, no isolated charges): at step 397 the last goal
# is gone and a round of new ones goes to the grid's nodes the robot has not
# touched or passed; the log's "refills" says when, where and how many.
# explorer_test's AFieldThatRunsDryIsRefilledWhereTheRobotHasNotBeen compares
# the same run with --refill-sources false.
touchgrasp_golden_test(NAME simulate-explore.field-run-dry-is-refilled
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --log explore-log.json --steps 500 --seed 1
          --log-interval 50 --estimate-grid 2 --estimate-grid-scale 1.5 --no-gap-sources --no-isolated-charges
  OUTPUT contacts.ply explore-log.json
  GOLDEN golden/field-run-dry.contacts.ply golden/field-run-dry.explore-log.json
  COMPARE_ARGS --tolerance-position 1e-6 ${log_ignores}
  EXPECT "explore-log.json /refills/0/round == 1" "explore-log.json /refills/0/sources_added > 0"
         "explore-log.json /intervals/7/live_sources/estimate > 0")
touchgrasp_exit_test(NAME simulate-explore.max-steps-below-steps EXIT_CODE 2 NO_FILES_CREATED
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --steps 300 --max-steps 200
  STDERR_MATCHES "max-steps")
touchgrasp_exit_test(NAME simulate-explore.bad-dropout EXIT_CODE 2 NO_FILES_CREATED
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --dropout 1.5
  STDERR_MATCHES "dropout")
touchgrasp_determinism_test(NAME simulate-explore.deterministic
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --steps 150 --seed 2
  OUTPUT contacts.ply)
# Out of reach: a clear message, an empty valid cloud, exit 0, no hang.
touchgrasp_golden_test(NAME simulate-explore.out-of-reach
  COMMAND simulate-explore ${CMAKE_CURRENT_SOURCE_DIR}/data/far_sphere.json -o contacts.ply --log explore-log.json
          --unreachable-budget 150
  OUTPUT contacts.ply explore-log.json
  GOLDEN golden/out-of-reach.contacts.ply golden/out-of-reach.explore-log.json
  COMPARE_ARGS ${log_ignores} EXPECT "explore-log.json /status == unreachable")
touchgrasp_exit_test(NAME simulate-explore.out-of-reach-message EXIT_CODE 0
  COMMAND simulate-explore ${CMAKE_CURRENT_SOURCE_DIR}/data/far_sphere.json -o contacts.ply --unreachable-budget 150
  STDERR_MATCHES "object out of reach")
touchgrasp_exit_test(NAME simulate-explore.missing-scene EXIT_CODE 2 NO_FILES_CREATED
  COMMAND simulate-explore ${CMAKE_CURRENT_SOURCE_DIR}/data/no_such_scene.json -o contacts.ply
  STDERR_MATCHES "no_such_scene.json")
touchgrasp_exit_test(NAME simulate-explore.bad-option EXIT_CODE 2 NO_FILES_CREATED
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --reach-radius -1
  STDERR_MATCHES "reach-radius")
touchgrasp_exit_test(NAME simulate-explore.bad-normal-source EXIT_CODE 2 NO_FILES_CREATED
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --normal-source normals
  STDERR_MATCHES "normal-source")
# The same scene and seed give the same cloud whatever the output name and
# whether --log is given (the gap sources' triangulation on the flat faces of
# the box and the cylinder used to depend on the heap layout; 2000 steps: the
# runs first differed at step 600).
foreach(scene box cylinder)
  add_test(NAME simulate-explore.same-cloud-any-command-line-${scene}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:simulate-explore> -DSCENE=${scenes}/${scene}.json -DSEED=1
            -DWORK_DIR=${PROJECT_BINARY_DIR}/golden/simulate-explore.same-cloud-any-command-line-${scene}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/same_cloud_any_command_line.cmake)
  set_tests_properties(simulate-explore.same-cloud-any-command-line-${scene} PROPERTIES LABELS determinism)
endforeach()
# The receiver, seed 103, 2000 steps under the default sensor model: the thumb
# base on the receiver's edge once got a contact normal nearly tangent to the
# penetration (the touched triangle's), the thumb spun up and the run died at
# control step 1062 ("simulation diverged"). With a box's normal kept when
# the triangle's is far off and the watchdog's re-solve from rest it completes
# (docs/robot.md, "Contacts", "Watchdog"). Seed 103 is a test seed: the known
# reproducer, not tuned on.
touchgrasp_exit_test(NAME simulate-explore.receiver-seed-103-completes EXIT_CODE 0
  COMMAND simulate-explore ${scenes}/receiver.json -o contacts.ply --seed 103
  LABELS slow)
