touchgrasp_tool(make-scene SOURCES main.cpp DEPENDS touchgrasp_viz touchgrasp_scene touchgrasp_core)
