touchgrasp_module(plan
  SOURCES point_index.cpp hand_shapes.cpp collision_checker.cpp approach_planner.cpp plan_options.cpp
  DEPENDS touchgrasp_core touchgrasp_geometry ${OMPL_LIBRARIES})
target_include_directories(touchgrasp_plan SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
