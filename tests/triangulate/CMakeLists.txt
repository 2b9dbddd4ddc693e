# Golden files of the tool on the sampled and contact-like clouds of
# tests/extract-faces/data (README there). Degenerate clouds give an empty
# mesh, a note on stderr and exit 0.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)
set(data ${PROJECT_SOURCE_DIR}/tests/extract-faces/data)
set(compare --tolerance-position 1e-9 --tolerance-relative 1e-6 --tolerance-absolute 1e-12)
foreach(case box-sparse patch-strays no-normals empty three line)
  touchgrasp_golden_test(NAME triangulate.${case}
    COMMAND triangulate ${data}/${case}.ply -o surface.ply --ascii --largest 10 --centres centres.json
    OUTPUT surface.ply centres.json
    GOLDEN golden/${case}.surface.ply golden/${case}.centres.json COMPARE_ARGS ${compare})
endforeach()
touchgrasp_determinism_test(NAME triangulate.deterministic
  COMMAND triangulate ${data}/box.ply -o surface.ply --centres centres.json OUTPUT surface.ply centres.json)
touchgrasp_exit_test(NAME triangulate.empty-says-so EXIT_CODE 0
  COMMAND triangulate ${data}/three.ply -o surface.ply STDERR_MATCHES "empty mesh: only 3 distinct")
touchgrasp_exit_test(NAME triangulate.bad-option EXIT_CODE 2 NO_FILES_CREATED
  COMMAND triangulate ${data}/box.ply --beta 3 -o surface.ply STDERR_MATCHES "beta")
