touchgrasp_unit_test(scene_test
  SOURCES scene_test.cpp mesh_scene_test.cpp scene_overrides_test.cpp
  DEPENDS touchgrasp_scene)
