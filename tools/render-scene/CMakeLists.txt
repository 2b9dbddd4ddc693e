touchgrasp_tool(render-scene SOURCES main.cpp
  DEPENDS touchgrasp_viz touchgrasp_evaluate touchgrasp_surface touchgrasp_scene touchgrasp_core)
