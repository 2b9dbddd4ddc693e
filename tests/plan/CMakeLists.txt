touchgrasp_unit_test(test_plan
  SOURCES test_point_index.cpp test_collision_checker.cpp test_approach_planner.cpp
  DEPENDS touchgrasp_plan)
