# Tool tests of render-cloud, render-grasps, render-scene, plot-bars,
# plot-lines, plot-coverage, make-scene and collect-results on a sampled box.
set(tg_render_test_tools sample-surface extract-faces filter-grasps render-cloud render-grasps render-scene
    make-scene plot-bars plot-lines plot-coverage collect-results)
touchgrasp_targets_exist(tg_render_test_ready ${tg_render_test_tools})
if(tg_render_test_ready)
  add_test(NAME render-tools
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_tools_test.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
  set_tests_properties(render-tools PROPERTIES LABELS "tools;viz" TIMEOUT 300)
endif()
