curvetrack_add_gtest(test_sim
  SOURCES test_kinematic_vehicle.cpp test_simulator.cpp test_sim_params.cpp test_sim_messages.cpp
  DEPS curvetrack_sim_lib curvetrack_sim_node curvetrack_model)
