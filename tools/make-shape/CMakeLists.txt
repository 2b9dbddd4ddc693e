touchgrasp_tool(make-shape SOURCES main.cpp DEPENDS touchgrasp_object_mesh)
