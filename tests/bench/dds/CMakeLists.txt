curvetrack_add_benchmark(bench_sample_rules SOURCES bench_sample_rules.cpp DEPS curvetrack_dds)
# A raw three-process ring forwarding one VehicleState: the yardstick of the lockstep hops.
# A plain executable (its own main: three processes), in build/bench/ with the benchmarks.
add_executable(bench_dds_ring bench_ring.cpp)
target_link_libraries(bench_dds_ring PRIVATE curvetrack_dds curvetrack_msgs)
set_target_properties(bench_dds_ring PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
