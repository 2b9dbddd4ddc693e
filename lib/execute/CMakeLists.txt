touchgrasp_module(execute
  SOURCES hand_model.cpp grasp_execution.cpp execution_options.cpp result_io.cpp execution_outcome.cpp sensed_verdict.cpp goal_selection.cpp
          attempt_controller.cpp approach.cpp closing.cpp lift.cpp
  DEPENDS touchgrasp_approach touchgrasp_cloud_geometry touchgrasp_explore touchgrasp_sim touchgrasp_robot touchgrasp_grasp touchgrasp_scene touchgrasp_core)
