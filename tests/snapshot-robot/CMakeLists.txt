include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)

set(scenes ${PROJECT_SOURCE_DIR}/data/scenes)

# The robot at its initial configuration with the fingers half closed and the
# elbow bent (no physics): pure kinematics of the URDF and the hand profile.
touchgrasp_golden_test(NAME snapshot-robot.posed
  COMMAND snapshot-robot ${scenes}/sphere.json -o robot.ply --no-object --segments 8 --closure 0.5
          --joint elbow=1.8 --ascii
  OUTPUT robot.ply GOLDEN golden/posed.ply
  COMPARE_ARGS --tolerance-position 1e-6)

# After 200 control steps of the touch demo on the sphere: physics, deterministic.
touchgrasp_golden_test(NAME snapshot-robot.touch-sphere
  COMMAND snapshot-robot ${scenes}/sphere.json -o touch.ply --steps 200 --segments 8
  OUTPUT touch.ply GOLDEN golden/touch-sphere.ply
  COMPARE_ARGS --tolerance-position 1e-6)
touchgrasp_determinism_test(NAME snapshot-robot.deterministic
  COMMAND snapshot-robot ${scenes}/sphere.json -o touch.ply --steps 150
  OUTPUT touch.ply)

touchgrasp_exit_test(NAME snapshot-robot.help EXIT_CODE 0 STDERR_MATCHES "" COMMAND snapshot-robot --help)
touchgrasp_exit_test(NAME snapshot-robot.missing-scene EXIT_CODE 2 STDERR_MATCHES "no_such_scene\\.json"
  NO_FILES_CREATED COMMAND snapshot-robot ${CMAKE_CURRENT_SOURCE_DIR}/no_such_scene.json -o robot.ply)
touchgrasp_exit_test(NAME snapshot-robot.unknown-joint EXIT_CODE 2 STDERR_MATCHES "knee"
  NO_FILES_CREATED COMMAND snapshot-robot ${scenes}/sphere.json -o robot.ply --joint knee=0.3)
touchgrasp_exit_test(NAME snapshot-robot.joint-beyond-limit EXIT_CODE 2 STDERR_MATCHES "elbow.*limits"
  NO_FILES_CREATED COMMAND snapshot-robot ${scenes}/sphere.json -o robot.ply --joint elbow=3.0)
touchgrasp_exit_test(NAME snapshot-robot.bad-steps EXIT_CODE 2 STDERR_MATCHES "steps"
  NO_FILES_CREATED COMMAND snapshot-robot ${scenes}/sphere.json -o robot.ply --steps -1)
