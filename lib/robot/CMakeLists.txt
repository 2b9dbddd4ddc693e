touchgrasp_module(robot
  SOURCES robot_model.cpp kinematics.cpp
  DEPENDS touchgrasp_hand touchgrasp_scene touchgrasp_core ${urdfdom_LIBRARIES})
target_include_directories(touchgrasp_robot SYSTEM PUBLIC ${urdfdom_INCLUDE_DIRS})
