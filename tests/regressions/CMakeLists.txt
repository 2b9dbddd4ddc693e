# Crash inputs found by fuzzing (manifest.txt, docs/reliability.md): each one
# runs through the tool that reads it, which must refuse it cleanly (exit 2,
# stderr naming the file, no output file) instead of crashing.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)
touchgrasp_manifest_tests(MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/manifest.txt PREFIX regressions
  FILE_DIR ${CMAKE_CURRENT_SOURCE_DIR} LABEL regressions NAME_BY_STEM)
