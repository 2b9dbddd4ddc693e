touchgrasp_unit_test(sim_test
  SOURCES sim_test.cpp
  DEPENDS touchgrasp_sim touchgrasp_object_mesh)
