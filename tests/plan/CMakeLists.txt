touchgrasp_unit_test(test_plan
  SOURCES point_index_test.cpp collision_checker_test.cpp approach_planner_test.cpp
  DEPENDS touchgrasp_plan)
