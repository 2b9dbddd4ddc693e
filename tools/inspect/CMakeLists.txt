touchgrasp_tool(inspect SOURCES main.cpp summary.cpp
  DEPENDS touchgrasp_core touchgrasp_hand touchgrasp_scene touchgrasp_object_mesh)
