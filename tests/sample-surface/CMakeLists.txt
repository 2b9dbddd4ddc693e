include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)

set(objects ${PROJECT_SOURCE_DIR}/data/objects)

# Golden clouds: fixed seeds, with and without noise, both encodings.
touchgrasp_golden_test(NAME sample-surface.box-clean
  COMMAND sample-surface ${objects}/box.off -o cloud.ply -n 300 --seed 7
  OUTPUT cloud.ply GOLDEN golden/box-clean.ply)
touchgrasp_golden_test(NAME sample-surface.sphere-noisy
  COMMAND sample-surface ${objects}/sphere.off -o cloud.ply -n 500 --seed 3
          --position-noise 0.001 --normal-noise 5 --ascii
  OUTPUT cloud.ply GOLDEN golden/sphere-noisy.ply)
touchgrasp_golden_test(NAME sample-surface.receiver-noisy
  COMMAND sample-surface ${objects}/receiver.off -o cloud.ply -n 400 --seed 11 --position-noise 0.0005
  OUTPUT cloud.ply GOLDEN golden/receiver-noisy.ply
  COMPARE_ARGS --ordered)
# Options from a --params file give the same cloud as the same flags.
touchgrasp_golden_test(NAME sample-surface.box-params
  COMMAND sample-surface ${objects}/box.off -o cloud.ply --params ${CMAKE_CURRENT_SOURCE_DIR}/cases/box-params.json
  OUTPUT cloud.ply GOLDEN golden/box-clean.ply)

# Same seed, same bytes (noise on, the large bunny).
touchgrasp_determinism_test(NAME sample-surface.deterministic
  COMMAND sample-surface ${objects}/bunny.ply -o cloud.ply -n 5000 --seed 5 --position-noise 0.0005 --normal-noise 3
  OUTPUT cloud.ply)

touchgrasp_exit_test(NAME sample-surface.help EXIT_CODE 0 STDERR_MATCHES "" COMMAND sample-surface --help)
touchgrasp_exit_test(NAME sample-surface.zero-count EXIT_CODE 2 STDERR_MATCHES "count" NO_FILES_CREATED
  COMMAND sample-surface ${objects}/box.off -o cloud.ply -n 0)
touchgrasp_exit_test(NAME sample-surface.negative-noise EXIT_CODE 2 STDERR_MATCHES "noise" NO_FILES_CREATED
  COMMAND sample-surface ${objects}/box.off -o cloud.ply --position-noise -0.1)
touchgrasp_exit_test(NAME sample-surface.missing-mesh EXIT_CODE 2 STDERR_MATCHES "no_such_mesh\\.off" NO_FILES_CREATED
  COMMAND sample-surface ${CMAKE_CURRENT_SOURCE_DIR}/no_such_mesh.off -o cloud.ply)

touchgrasp_unit_test(sample-surface_pcl_test SOURCES pcl_read_test.cpp DEPENDS touchgrasp_object_mesh ${PCL_LIBRARIES})
target_include_directories(sample-surface_pcl_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(sample-surface_pcl_test PRIVATE ${PCL_DEFINITIONS})

# --scene: the cloud in the world frame at the scene's object pose (the
# receiver turned 90 degrees about z and moved to (0.4, 0, 0.2)); the same
# samples as receiver-noisy without noise, posed (tests/scene checks the map).
touchgrasp_golden_test(NAME sample-surface.receiver-in-scene
  COMMAND sample-surface ${objects}/receiver.off -o cloud.ply -n 400 --seed 11
          --scene ${PROJECT_SOURCE_DIR}/data/scenes/receiver_yaw90.json
  OUTPUT cloud.ply GOLDEN golden/receiver-in-scene.ply)
touchgrasp_exit_test(NAME sample-surface.missing-scene EXIT_CODE 2 STDERR_MATCHES "no_such_scene\\.json" NO_FILES_CREATED
  COMMAND sample-surface ${objects}/box.off -o cloud.ply --scene ${CMAKE_CURRENT_SOURCE_DIR}/no_such_scene.json)
