touchgrasp_unit_test(object_mesh_test
  SOURCES sampling_test.cpp mesh_distance_test.cpp mesh_topology_test.cpp simplify_test.cpp objects_test.cpp shapes_test.cpp
  DEPENDS touchgrasp_object_mesh)
