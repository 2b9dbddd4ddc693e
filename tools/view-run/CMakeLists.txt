touchgrasp_tool(view-run SOURCES main.cpp DEPENDS touchgrasp_view)
