# The golden-file harness itself (tests/golden.cmake, tests/README.md): no
# golden file holds an absolute path, and the checks it adds can fail.
include(${PROJECT_SOURCE_DIR}/tests/golden.cmake)

add_test(NAME golden.no-absolute-paths
  COMMAND ${CMAKE_COMMAND} -DGOLDEN_ROOT=${PROJECT_SOURCE_DIR}/tests -P ${PROJECT_SOURCE_DIR}/tests/golden_paths.cmake)
set_tests_properties(golden.no-absolute-paths PROPERTIES LABELS "harness")

# The scan finds an absolute path (and only it: a JSON pointer and a relative
# path in the other fixture are not reported).
add_test(NAME golden.absolute-path-detected
  COMMAND ${CMAKE_COMMAND} -DGOLDEN_ROOT=${CMAKE_CURRENT_SOURCE_DIR}/cases -DGOLDEN_FOLDER_NAME=bad-golden
          -P ${PROJECT_SOURCE_DIR}/tests/golden_paths.cmake)
set_tests_properties(golden.absolute-path-detected PROPERTIES LABELS "harness"
  PASS_REGULAR_EXPRESSION "bad-golden/with-path.json: \"source\": \"/home/someone"
  FAIL_REGULAR_EXPRESSION "relative.json")

# An EXPECT that does not hold fails the test although the golden file matches.
set(box_summary COMMAND inspect ${PROJECT_SOURCE_DIR}/data/objects/box.off -o summary.json
  OUTPUT summary.json GOLDEN ${PROJECT_SOURCE_DIR}/tests/inspect/golden/box-off.json)
touchgrasp_golden_test(NAME golden.expect-holds ${box_summary}
  EXPECT "summary.json /kind == mesh" "summary.json /mesh/closed == true" "summary.json /mesh/area > 0.04"
         "summary.json /mesh/area <= 0.043" "summary.json /mesh/bounds/size/2 >= 0.15")
touchgrasp_golden_test(NAME golden.expect-text-fails ${box_summary} EXPECT "summary.json /kind == cloud")
set_tests_properties(golden.expect-text-fails PROPERTIES
  PASS_REGULAR_EXPRESSION "EXPECT summary.json /kind == cloud: summary.json /kind is mesh")
touchgrasp_golden_test(NAME golden.expect-number-fails ${box_summary} EXPECT "summary.json /mesh/area > 0.05")
set_tests_properties(golden.expect-number-fails PROPERTIES
  PASS_REGULAR_EXPRESSION "EXPECT summary.json /mesh/area > 0.05: summary.json /mesh/area is 0.04")
touchgrasp_golden_test(NAME golden.expect-missing-fails ${box_summary} EXPECT "summary.json /mesh/no_such_key == 1")
set_tests_properties(golden.expect-missing-fails PROPERTIES
  PASS_REGULAR_EXPRESSION "summary.json has no value at /mesh/no_such_key")
