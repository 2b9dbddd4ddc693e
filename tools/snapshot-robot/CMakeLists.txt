touchgrasp_tool(snapshot-robot SOURCES main.cpp DEPENDS touchgrasp_sim)
