touchgrasp_tool(plot-lines SOURCES main.cpp DEPENDS touchgrasp_viz touchgrasp_core)
