touchgrasp_tool(sample-surface SOURCES main.cpp DEPENDS touchgrasp_object_mesh touchgrasp_scene)
