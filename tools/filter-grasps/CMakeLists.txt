touchgrasp_tool(filter-grasps SOURCES main.cpp DEPENDS touchgrasp_grasp touchgrasp_hand touchgrasp_core)
