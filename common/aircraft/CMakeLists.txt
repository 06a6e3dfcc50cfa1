# The vehicle side of the sim: 6-DOF fixed wing (Beard & McLain Aerosonde), trim, autopilot,
# Dryden wind, sensors, and the SimulatedVehicle interface. Pure C++/Eigen, no DDS.
curvetrack_add_library(curvetrack_aircraft
  SOURCES aircraft_params.cpp fixed_wing_dynamics.cpp trim.cpp wind.cpp autopilot.cpp fixed_wing_vehicle.cpp sensors.cpp
  DEPS curvetrack_core Eigen3::Eigen)
