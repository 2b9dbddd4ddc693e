touchgrasp_unit_test(test_execute
  SOURCES hand_model_test.cpp grasp_execution_test.cpp grasp_hold_test.cpp
  DEPENDS touchgrasp_execute touchgrasp_faces touchgrasp_surface)
