touchgrasp_tool(sample-surface SOURCES main.cpp DEPENDS touchgrasp_surface touchgrasp_scene)
