touchgrasp_unit_test(approach_test
  SOURCES point_index_test.cpp collision_checker_test.cpp approach_planner_test.cpp
  DEPENDS touchgrasp_approach)
