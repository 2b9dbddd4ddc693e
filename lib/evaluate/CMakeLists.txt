touchgrasp_module(evaluate
  SOURCES cloud_evaluation.cpp
  DEPENDS touchgrasp_core touchgrasp_scene touchgrasp_object_mesh)
