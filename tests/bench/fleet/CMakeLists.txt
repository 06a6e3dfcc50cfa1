# N vehicles in realtime (bench_fleet_realtime.py runs them): the onboard loop's latency from a
# recording. A plain executable (it reads a file), in build/bench/ with the benchmarks.
add_executable(bench_loop_latency bench_loop_latency.cpp)
target_link_libraries(bench_loop_latency PRIVATE curvetrack_report_lib curvetrack_mcap curvetrack_msgs)
set_target_properties(bench_loop_latency PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
