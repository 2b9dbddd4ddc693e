# Run by the regenerate-golden target (tests/golden.cmake):
#   cmake -DBINARY_DIR=<build> -DCTEST=<ctest> -P regenerate_golden.cmake
# Re-runs the golden tests with TOUCHGRASP_REGENERATE_GOLDEN=1, so each
# compares its outputs with its golden files through compare-outputs and
# rewrites the changed ones (golden_driver.cmake), then lists every file that
# is not byte-identical: changed (rewritten, with what changed), new, or
# within tolerance (kept). The
# environment variable TOUCHGRASP_REGENERATE_ONLY, when set, is a ctest -R
# regular expression that limits which tests regenerate (in a tree shared with
# others, regenerate only your own tool's files).

set(log "${BINARY_DIR}/golden/regenerated.txt")
file(REMOVE "${log}")
set(filter)
if(NOT "$ENV{TOUCHGRASP_REGENERATE_ONLY}" STREQUAL "")
  set(filter -R "$ENV{TOUCHGRASP_REGENERATE_ONLY}")
endif()
set(ENV{TOUCHGRASP_REGENERATE_GOLDEN} 1)
execute_process(COMMAND "${CTEST}" --test-dir "${BINARY_DIR}" -L golden ${filter} --output-on-failure
  RESULT_VARIABLE result)
if(EXISTS "${log}")
  file(READ "${log}" changed)
  message("Golden files not byte-identical to their run (changed and new ones were rewritten -- look at each one before you commit it):\n${changed}")
else()
  message("Every golden file is byte-identical to its run.")
endif()
if(NOT result EQUAL 0)
  message(FATAL_ERROR "Some golden tests failed (see above); their files were not regenerated.")
endif()
