# The pipeline's make rules with stand-in tools (always), and the real
# `quick` experiments once every tool they run exists in this build.
add_test(NAME pipelines.make
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_pipeline_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(pipelines.make PROPERTIES LABELS "pipelines" TIMEOUT 300)

set(tg_quick_tools make-scene simulate-explore triangulate extract-faces filter-grasps execute-grasp
    evaluate-cloud render-scene render-cloud render-grasps plot-coverage collect-results plot-bars plot-lines)
touchgrasp_targets_exist(tg_quick_ready ${tg_quick_tools})
if(tg_quick_ready)
  add_test(NAME pipelines.quick
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/quick_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/bin)
  set_tests_properties(pipelines.quick PROPERTIES LABELS "pipelines;slow" TIMEOUT 1800)
endif()
