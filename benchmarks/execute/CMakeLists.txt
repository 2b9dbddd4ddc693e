add_executable(bench_execute_planning bench_planning.cpp)
target_link_libraries(bench_execute_planning PRIVATE touchgrasp_execute touchgrasp_faces touchgrasp_object_mesh
                      benchmark::benchmark)
target_compile_options(bench_execute_planning PRIVATE ${TOUCHGRASP_WARNINGS})
set_target_properties(bench_execute_planning PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
