# The onboard state estimator: an EKF over (x, y, psi, v, psi_rate, wind) fusing GNSS, IMU and
# airspeed by their stamps. Pure C++/Eigen, no DDS (services/estimator wraps it).
curvetrack_add_library(curvetrack_estimation
  SOURCES chi_square.cpp tracking_ekf.cpp
  DEPS curvetrack_core Eigen3::Eigen)

# The estimate's message conversion (idl/VehicleState.idl), apart so the EKF stays free of the IDL types.
curvetrack_add_library(curvetrack_vehicle_state_message
  SOURCES vehicle_state_message.cpp
  DEPS curvetrack_estimation curvetrack_msgs curvetrack_time)
