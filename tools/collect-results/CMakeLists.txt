touchgrasp_tool(collect-results SOURCES main.cpp DEPENDS touchgrasp_viz touchgrasp_core)
