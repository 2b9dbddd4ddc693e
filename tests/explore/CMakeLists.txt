touchgrasp_unit_test(explore_test
  SOURCES potential_field_test.cpp contact_recorder_test.cpp reconfiguration_test.cpp exploration_field_test.cpp
          triangulation_determinism_test.cpp
  DEPENDS touchgrasp_explore)
# The explorer on the simulation (a few seconds of physics per test).
touchgrasp_unit_test(explorer_test
  SOURCES explorer_test.cpp
  DEPENDS touchgrasp_explore touchgrasp_evaluate touchgrasp_object_mesh)
