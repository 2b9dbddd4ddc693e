# The golden-file comparator behind compare-outputs (tests/README.md), a
# library so the unit tests and the tool share it.
touchgrasp_module(compare SOURCES compare.cpp DEPENDS touchgrasp_core)
