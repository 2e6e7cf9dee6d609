# Micro-benchmarks with Google Benchmark (never run by the tests: timings are reported, not asserted).
find_package(benchmark REQUIRED)
add_executable(ves_bench_labels LabelLayoutBench.cpp)
target_include_directories(ves_bench_labels PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit)
target_link_libraries(ves_bench_labels PRIVATE ves_core ves_warnings benchmark::benchmark)
set_target_properties(ves_bench_labels PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
