touchgrasp_tool(execute-grasp SOURCES main.cpp DEPENDS touchgrasp_execute)
