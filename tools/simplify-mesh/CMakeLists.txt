touchgrasp_tool(simplify-mesh SOURCES main.cpp DEPENDS touchgrasp_object_mesh)
