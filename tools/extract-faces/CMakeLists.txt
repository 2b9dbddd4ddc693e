touchgrasp_tool(extract-faces SOURCES main.cpp DEPENDS touchgrasp_faces touchgrasp_core)
