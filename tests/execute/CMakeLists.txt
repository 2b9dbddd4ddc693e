touchgrasp_unit_test(test_execute
  SOURCES test_hand_model.cpp test_grasp_execution.cpp test_grasp_hold.cpp
  DEPENDS touchgrasp_execute touchgrasp_faces touchgrasp_surface)
