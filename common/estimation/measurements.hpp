// What the estimator consumes: the fields of idl/Gnss.idl, Imu.idl and Airspeed.idl it uses,
// stamps in seconds on the estimator's clock (sim time under use_sim_time). The estimator
// service fills these from the DDS samples.
#pragma once

namespace curvetrack::estimation {

struct GnssMeasurement {
  double stamp = 0.0;  // measurement time [s]
  bool fix = true;     // false: the receiver has no fix; the other fields are ignored
  double x = 0.0, y = 0.0;    // ENU [m]
  double vx = 0.0, vy = 0.0;  // ground velocity ENU [m/s]
  double position_std = 0.0, velocity_std = 0.0;  // per axis, 1-sigma
};

struct ImuMeasurement {
  double stamp = 0.0;
  double heading = 0.0;   // ENU, from +x counter-clockwise [rad]
  double yaw_rate = 0.0;  // [rad/s]
  double heading_std = 0.0, yaw_rate_std = 0.0;
  // Attitude, used to correct for the air velocity not pointing along the nose in a bank
  // (see TrackingEkf); 0 if the AHRS does not provide it.
  double roll = 0.0, pitch = 0.0;  // [rad]
};

struct AirspeedMeasurement {
  double stamp = 0.0;
  double airspeed = 0.0;  // [m/s]
  double airspeed_std = 0.0;
};

}  // namespace curvetrack::estimation
