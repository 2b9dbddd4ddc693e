# evaluate-cloud on a fixed cloud over the upper half of the bundled sphere
# (data/sphere_contacts.ply: 150 points, every fifth 1 mm off the surface,
# normals tilted by 5 degrees, steps 1..400), posed by the scene or given a
# world mesh; bad input.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
touchgrasp_golden_test(NAME evaluate-cloud.sphere-scene
  COMMAND evaluate-cloud ${data}/sphere_contacts.ply --scene ${PROJECT_SOURCE_DIR}/data/scenes/sphere.json
          -o report.json --radius 0.01
  OUTPUT report.json GOLDEN golden/sphere-scene.report.json)
touchgrasp_determinism_test(NAME evaluate-cloud.deterministic
  COMMAND evaluate-cloud ${data}/sphere_contacts.ply --scene ${PROJECT_SOURCE_DIR}/data/scenes/sphere.json -o report.json
  OUTPUT report.json)
touchgrasp_exit_test(NAME evaluate-cloud.no-mesh EXIT_CODE 2 NO_FILES_CREATED
  COMMAND evaluate-cloud ${data}/sphere_contacts.ply -o report.json STDERR_MATCHES "MESH")
touchgrasp_exit_test(NAME evaluate-cloud.missing-cloud EXIT_CODE 2 NO_FILES_CREATED
  COMMAND evaluate-cloud ${data}/no_such.ply ${PROJECT_SOURCE_DIR}/data/objects/sphere.off -o report.json
  STDERR_MATCHES "no_such.ply")
touchgrasp_exit_test(NAME evaluate-cloud.bad-radius EXIT_CODE 2 NO_FILES_CREATED
  COMMAND evaluate-cloud ${data}/sphere_contacts.ply ${PROJECT_SOURCE_DIR}/data/objects/sphere.off -o report.json
          --radius 0
  STDERR_MATCHES "radius")
