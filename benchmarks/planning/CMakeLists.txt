# Google Benchmark programs of the planning stages (docs/planning.md, "Speed").
# Run: build/benchmarks/bench_faces, bench_grasps, bench_triangulate.
foreach(name faces grasps triangulate)
  add_executable(bench_${name} bench_${name}.cpp)
  target_compile_options(bench_${name} PRIVATE ${TOUCHGRASP_WARNINGS})
  target_compile_definitions(bench_${name} PRIVATE TOUCHGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_${name} PRIVATE touchgrasp_object_mesh touchgrasp_core benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
endforeach()
target_link_libraries(bench_faces PRIVATE touchgrasp_faces ${PCL_LIBRARIES})
target_include_directories(bench_faces SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(bench_grasps PRIVATE touchgrasp_grasp)
target_link_libraries(bench_triangulate PRIVATE touchgrasp_cloud_geometry CGAL::CGAL)
