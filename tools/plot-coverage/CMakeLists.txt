touchgrasp_tool(plot-coverage SOURCES main.cpp DEPENDS touchgrasp_viz touchgrasp_core)
