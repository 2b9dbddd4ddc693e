touchgrasp_tool(plot-bars SOURCES main.cpp DEPENDS touchgrasp_viz touchgrasp_core)
