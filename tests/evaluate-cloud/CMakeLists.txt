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
# The recorded clouds (data/recorded/, made under the default tactile sensor
# model) score within stated bounds: distance to the true surface median
# 0.05-1 mm (near, not on it), p95 under 3 mm; mean normal error under 12
# degrees on the sphere (the issue's target), under 25 on the bunny and
# under 30 on the box and the receiver, whose edges and corners give the
# contacts there the normal of a neighbouring face (measured 2026-12-16:
# 5.4, 15.4, 21.0, 18.8 degrees; data/recorded/README.md).
foreach(spec "sphere 12" "box 30" "receiver 30" "bunny 25")
  separate_arguments(spec)
  list(GET spec 0 name)
  list(GET spec 1 max_normal_error)
  set(work ${PROJECT_BINARY_DIR}/golden/evaluate-cloud.recorded-${name})
  file(MAKE_DIRECTORY ${work})
  add_test(NAME evaluate-cloud.recorded-${name}-within-bounds
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:evaluate-cloud> -DFOLDER=${PROJECT_SOURCE_DIR}/data/recorded/${name}
            -DREPORT=${work}/report.json -DMIN_MEDIAN=0.00005 -DMAX_MEDIAN=0.001 -DMAX_P95=0.003
            -DMAX_NORMAL_ERROR=${max_normal_error} -P ${CMAKE_CURRENT_SOURCE_DIR}/recorded_cloud_bounds.cmake)
endforeach()
