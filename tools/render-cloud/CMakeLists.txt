touchgrasp_tool(render-cloud SOURCES main.cpp DEPENDS touchgrasp_viz touchgrasp_core)
