# The estimator is fed by the aircraft library's sensor models (as in the sim), so these tests
# also check that the two agree on conventions.
curvetrack_add_gtest(test_estimation
  SOURCES test_chi_square.cpp test_tracking_ekf.cpp test_ekf_on_sim_data.cpp
  DEPS curvetrack_estimation curvetrack_aircraft)

# The estimate's message conversion (estimation/vehicle_state_message.hpp).
curvetrack_add_gtest(test_vehicle_state_message
  SOURCES test_vehicle_state_message.cpp
  DEPS curvetrack_vehicle_state_message)
