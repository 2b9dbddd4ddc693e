touchgrasp_unit_test(extract_faces_objects_test SOURCES objects_test.cpp
  DEPENDS touchgrasp_faces touchgrasp_object_mesh touchgrasp_core)

# Golden files of the tool on clouds sampled from data/objects (data/README.md
# says how each input was made).
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(compare --tolerance-relative 1e-6 --tolerance-absolute 1e-9)
foreach(case box box-noisy cylinder receiver sphere empty three line)
  touchgrasp_golden_test(NAME extract-faces.${case}
    COMMAND extract-faces ${data}/${case}.ply -o faces.json
    OUTPUT faces.json GOLDEN golden/${case}.faces.json COMPARE_ARGS ${compare})
endforeach()
touchgrasp_golden_test(NAME extract-faces.box-estimated-normals
  COMMAND extract-faces ${data}/no-normals.ply --estimate-normals --min-points 3 -o faces.json
  OUTPUT faces.json GOLDEN golden/no-normals.faces.json COMPARE_ARGS ${compare})
touchgrasp_determinism_test(NAME extract-faces.deterministic
  COMMAND extract-faces ${data}/box-noisy.ply -o faces.json OUTPUT faces.json)
touchgrasp_exit_test(NAME extract-faces.no-normals EXIT_CODE 2 NO_FILES_CREATED
  COMMAND extract-faces ${data}/no-normals.ply -o faces.json
  STDERR_MATCHES "no-normals.ply: the cloud has no normals")
touchgrasp_exit_test(NAME extract-faces.missing-input EXIT_CODE 2 NO_FILES_CREATED
  COMMAND extract-faces ${data}/does-not-exist.ply -o faces.json STDERR_MATCHES "does-not-exist.ply")
touchgrasp_exit_test(NAME extract-faces.bad-option EXIT_CODE 2 NO_FILES_CREATED
  COMMAND extract-faces ${data}/box.ply --angle-threshold 0 -o faces.json STDERR_MATCHES "angle-threshold")
