# Sim speed: steps/s per model in-process (Google Benchmark), and lockstep steps/s over DDS
# against a trivial responder process (bench_sim_lockstep_dds prints the figure).
curvetrack_add_benchmark(bench_sim SOURCES bench_sim.cpp DEPS curvetrack_sim_lib)
add_executable(bench_sim_lockstep_dds bench_sim_lockstep_dds.cpp)
target_link_libraries(bench_sim_lockstep_dds PRIVATE curvetrack_test_process)
set_target_properties(bench_sim_lockstep_dds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
if(TARGET curvetrack-scripted-commander)
  add_dependencies(bench_sim_lockstep_dds curvetrack-sim curvetrack-estimator curvetrack-scripted-commander)
endif()
