touchgrasp_unit_test(robot_test
  SOURCES robot_test.cpp
  DEPENDS touchgrasp_robot)
