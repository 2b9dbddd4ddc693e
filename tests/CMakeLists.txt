# Golden-file harness (touchgrasp_golden_test), then one folder per module or tool.
include(${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake OPTIONAL)
touchgrasp_add_children()
