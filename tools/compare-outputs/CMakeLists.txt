touchgrasp_tool(compare-outputs SOURCES main.cpp DEPENDS touchgrasp_compare)
