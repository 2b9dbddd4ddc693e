touchgrasp_module(scene
  SOURCES scene.cpp mesh_scene.cpp scene_overrides.cpp
  DEPENDS touchgrasp_core)
# Where data_directory() looks when TOUCHGRASP_DATA_DIR is not set.
target_compile_definitions(touchgrasp_scene PRIVATE TOUCHGRASP_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
