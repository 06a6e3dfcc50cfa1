curvetrack_add_gtest(test_aircraft
  SOURCES test_trim_and_dynamics.cpp test_autopilot.cpp test_wind.cpp test_sensors.cpp test_vehicle.cpp
  DEPS curvetrack_aircraft)
