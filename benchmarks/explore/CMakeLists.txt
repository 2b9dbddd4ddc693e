# Google Benchmark of the exploration. Run:
# build/benchmarks/bench_explore --benchmark_counters_tabular=true
add_executable(bench_explore bench_explore.cpp)
target_compile_options(bench_explore PRIVATE ${TOUCHGRASP_WARNINGS})
target_link_libraries(bench_explore PRIVATE touchgrasp_explore benchmark::benchmark)
set_target_properties(bench_explore PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
