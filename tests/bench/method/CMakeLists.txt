curvetrack_add_benchmark(bench_method SOURCES bench_method.cpp DEPS curvetrack_learning)
target_link_libraries(bench_method PRIVATE curvetrack_test_support)  # CURVETRACK_SOURCE_DIR for the path file
