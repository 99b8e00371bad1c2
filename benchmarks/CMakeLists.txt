# Google Benchmark timings (not tests: speed is measured here and in `workbench bench`, never
# asserted in a unit test).
add_executable(cgw_benchmarks visibility_benchmark.cpp texture_benchmark.cpp color_benchmark.cpp)
target_link_libraries(cgw_benchmarks PRIVATE cgw_core cgw_workbench benchmark::benchmark)
target_compile_definitions(cgw_benchmarks PRIVATE CGW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
