touchgrasp_unit_test(core_tests
  SOURCES ply_cloud_test.cpp mesh_io_test.cpp file_io_test.cpp json_io_test.cpp tool_test.cpp option_list_test.cpp random_test.cpp parallel_test.cpp radix_sort_test.cpp boxed_test.cpp forked_test.cpp
    parser_robustness_test.cpp
  DEPENDS touchgrasp_core)

# PCL only here: a PCL translation unit costs ~8 s, and only this test needs it.
touchgrasp_unit_test(core_pcl_tests
  SOURCES pcl_interop_test.cpp
  DEPENDS touchgrasp_core ${PCL_LIBRARIES})
target_include_directories(core_pcl_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
