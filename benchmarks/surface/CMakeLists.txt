# Google Benchmark program of lib/object_mesh. Run: build/benchmarks/bench_surface
add_executable(bench_surface bench_surface.cpp)
target_compile_options(bench_surface PRIVATE ${TOUCHGRASP_WARNINGS})
target_compile_definitions(bench_surface PRIVATE TOUCHGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_surface PRIVATE touchgrasp_object_mesh touchgrasp_core benchmark::benchmark benchmark::benchmark_main)
set_target_properties(bench_surface PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
