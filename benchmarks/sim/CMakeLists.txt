# Google Benchmark program of lib/sim. Run: build/benchmarks/bench_sim --benchmark_counters_tabular=true
add_executable(bench_sim sim_benchmark.cpp)
target_compile_options(bench_sim PRIVATE ${TOUCHGRASP_WARNINGS})
target_compile_definitions(bench_sim PRIVATE TOUCHGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_sim PRIVATE touchgrasp_sim benchmark::benchmark benchmark::benchmark_main)
set_target_properties(bench_sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
