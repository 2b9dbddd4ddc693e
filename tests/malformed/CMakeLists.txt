# The malformed-input catalogue (manifest.txt): each line becomes the ctest
# malformed.<file>[.<n>] that runs the reading tool on the bad file and
# requires exit status 2, stderr naming the file, and an empty run folder.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)
touchgrasp_manifest_tests(MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/manifest.txt PREFIX malformed
  FILE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/files LABEL malformed NUMBER_REPEATS)
