include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)

set(cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(scenes ${PROJECT_SOURCE_DIR}/data/scenes)
# The data document names its inputs by absolute path (the test's folders).
set(view_compare --ignore /inputs --ignore /object/mesh --ignore /robot/urdf --ignore /poses/*/source)

# The box lifted by its best affordance (cases/README.md): object, robot,
# contacts, faces, grasps, the result's path, targets and trajectory, and the
# execution's poses. The robot is drawn coarse (--segments 4) to keep the golden small.
touchgrasp_golden_test(NAME view-run.box-execution
  COMMAND view-run ${scenes}/box.json -o view.html --data data.json --segments 4
          --contacts ${cases}/box-contacts.ply --faces ${cases}/box.faces.json --grasps ${cases}/box.grasps.json
          --result ${cases}/box.result.json --poses ${cases}/box.execute-poses.json
  OUTPUT data.json GOLDEN golden/box-execution.data.json COMPARE_ARGS ${view_compare})
touchgrasp_determinism_test(NAME view-run.deterministic
  COMMAND view-run ${scenes}/sphere.json -o view.html --contacts ${cases}/sphere-300.contacts.ply
          --poses ${cases}/sphere-300.poses.json
  OUTPUT view.html)

touchgrasp_exit_test(NAME view-run.help EXIT_CODE 0 STDERR_MATCHES "" COMMAND view-run --help)
touchgrasp_exit_test(NAME view-run.missing-scene EXIT_CODE 2 STDERR_MATCHES "no_such_scene\\.json"
  NO_FILES_CREATED COMMAND view-run ${CMAKE_CURRENT_SOURCE_DIR}/no_such_scene.json -o view.html)
touchgrasp_exit_test(NAME view-run.missing-contacts EXIT_CODE 2 STDERR_MATCHES "no_such\\.ply"
  NO_FILES_CREATED COMMAND view-run ${scenes}/sphere.json -o view.html --contacts ${cases}/no_such.ply)
touchgrasp_exit_test(NAME view-run.poses-of-another-robot EXIT_CODE 2 STDERR_MATCHES "other-robot\\.poses\\.json: recorded 17 links, the scene.s robot has 18"
  NO_FILES_CREATED COMMAND view-run ${scenes}/sphere.json -o view.html --poses ${cases}/other-robot.poses.json)
touchgrasp_exit_test(NAME view-run.bad-poses EXIT_CODE 2 STDERR_MATCHES "bad-quaternion\\.poses\\.json.*unit length"
  NO_FILES_CREATED COMMAND view-run ${scenes}/sphere.json -o view.html --poses ${cases}/bad-quaternion.poses.json)
touchgrasp_exit_test(NAME view-run.result-not-a-result EXIT_CODE 2 STDERR_MATCHES "box\\.grasps\\.json"
  NO_FILES_CREATED COMMAND view-run ${scenes}/box.json -o view.html --result ${cases}/box.grasps.json)
touchgrasp_exit_test(NAME view-run.three-missing EXIT_CODE 2 STDERR_MATCHES "no_three/three\\.min\\.js.*libjs-three"
  NO_FILES_CREATED COMMAND view-run ${scenes}/sphere.json -o view.html --three-dir ${CMAKE_CURRENT_SOURCE_DIR}/no_three)
touchgrasp_exit_test(NAME view-run.bad-poses-every EXIT_CODE 2 STDERR_MATCHES "poses-every"
  NO_FILES_CREATED COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --steps 1 --poses p.json --poses-every 0)

# The page in headless Chromium (label browser): loads without errors, shows
# the object where the scene puts it, and at step N exactly the contacts of
# steps up to N.
find_package(PNG REQUIRED)
touchgrasp_unit_test(view_run_browser_test
  SOURCES browser_test.cpp
  DEPENDS touchgrasp_core PNG::PNG
  LABELS browser)
add_dependencies(view_run_browser_test view-run)

# The pose recorder and reader.
touchgrasp_unit_test(pose_recorder_test
  SOURCES pose_recorder_test.cpp
  DEPENDS touchgrasp_sim)

# The recorders as the tools run them: the sphere's first 20 exploration
# steps every 5 steps, and the box's execution every 100 control steps (one
# segment, the attempt that lifts). Positions are rounded to 1e-6 m in the
# file, so another libm may move a value by one unit of that rounding.
touchgrasp_golden_test(NAME view-run.explore-poses
  COMMAND simulate-explore ${scenes}/sphere.json -o contacts.ply --steps 20 --poses poses.json
  OUTPUT poses.json GOLDEN golden/sphere-20.poses.json COMPARE_ARGS --tolerance-absolute 2e-6)
touchgrasp_golden_test(NAME view-run.execute-poses
  COMMAND execute-grasp ${scenes}/box.json ${cases}/box-contacts.ply ${cases}/box.grasps.json -o result.json
          --seed 3 --no-timings --poses poses.json --poses-every 100
  OUTPUT poses.json GOLDEN golden/box-execute.poses.json COMPARE_ARGS --tolerance-absolute 2e-6)
