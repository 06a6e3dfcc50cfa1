curvetrack_add_gtest(test_sim
  SOURCES test_kinematic_vehicle.cpp test_simulator.cpp test_sim_params.cpp test_sim_messages.cpp test_lockstep_barrier.cpp
    test_loop_timing.cpp test_run_summary.cpp
  DEPS curvetrack_sim_lib curvetrack_sim_messages curvetrack_path_message curvetrack_model yaml-cpp)
