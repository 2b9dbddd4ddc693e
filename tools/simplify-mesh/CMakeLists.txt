touchgrasp_tool(simplify-mesh SOURCES main.cpp DEPENDS touchgrasp_surface)
