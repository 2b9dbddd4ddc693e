touchgrasp_unit_test(evaluate_test
  SOURCES cloud_evaluation_test.cpp
  DEPENDS touchgrasp_evaluate)
