# Tool checks of execute-grasp (exit status, no output on failure,
# no_valid_grasp, determinism); the inputs are made by the planning tools.
add_test(NAME execute-grasp.tool-checks
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_tool_checks.sh ${PROJECT_BINARY_DIR}/bin
          ${PROJECT_SOURCE_DIR}/data ${PROJECT_BINARY_DIR}/tests/execute-grasp/work)
set_tests_properties(execute-grasp.tool-checks PROPERTIES LABELS "tool" TIMEOUT 300)
