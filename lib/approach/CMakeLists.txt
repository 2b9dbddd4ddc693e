touchgrasp_module(approach
  SOURCES point_index.cpp hand_shapes.cpp collision_checker.cpp approach_planner.cpp approach_options.cpp
  DEPENDS touchgrasp_core touchgrasp_cloud_geometry ${OMPL_LIBRARIES})
target_include_directories(touchgrasp_approach SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
