add_executable(polyblend_bench bench_main.cpp bench_blend.cpp bench_construction.cpp bench_pipeline.cpp bench_turning_function.cpp bench_weights.cpp)
target_link_libraries(polyblend_bench PRIVATE polyblend::polyblend benchmark::benchmark)
target_compile_definitions(polyblend_bench PRIVATE POLYBLEND_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")

# A measurement, not a benchmark: d_max on resampled copies (doc/performance.md).
add_executable(dmax_resampling dmax_resampling.cpp)
target_link_libraries(dmax_resampling PRIVATE polyblend::polyblend)

# A measurement: time and peak memory of a 100,000-vertex construction (doc/reliability.md).
add_executable(construction_memory construction_memory.cpp)
target_link_libraries(construction_memory PRIVATE polyblend::polyblend)

# A measurement: peak memory of reading a hierarchy file (doc/reliability.md).
add_executable(hierarchy_json_memory hierarchy_json_memory.cpp)
target_link_libraries(hierarchy_json_memory PRIVATE polyblend::numeric)
