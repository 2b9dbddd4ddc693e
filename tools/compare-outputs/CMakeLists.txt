# The comparator lives in a small library so tests/compare-outputs can call it directly.
touchgrasp_module(compare_outputs SOURCES compare.cpp DEPENDS touchgrasp_core)
target_include_directories(touchgrasp_compare_outputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
touchgrasp_tool(compare-outputs SOURCES main.cpp DEPENDS touchgrasp_compare_outputs)
