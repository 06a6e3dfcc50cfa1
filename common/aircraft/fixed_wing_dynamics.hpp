// 6-DOF rigid-body fixed-wing equations of motion (Beard & McLain 2012, eqs. 3.14-3.17 and ch. 4),
// integrated by classical RK4 at a fixed step.
//
// Internal frames are the book's: inertial NED (north, east, down) and body FRD (forward, right,
// down). Attitude is a unit quaternion (scalar first, body -> NED), renormalised after each step,
// so there is no gimbal lock. The ENU interface of the project lives in frames.hpp and
// fixed_wing_vehicle.hpp.
#pragma once

#include <Eigen/Core>

#include "aircraft/aircraft_params.hpp"

namespace curvetrack::aircraft {

// Control-surface deflections [rad] and throttle [0, 1]. Positive elevator = trailing edge down
// (nose-down moment with the book's C_m_delta_e < 0).
struct ControlSurfaces {
  double elevator = 0.0;
  double aileron = 0.0;
  double rudder = 0.0;
  double throttle = 0.0;
};

struct RigidBodyState {
  Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d velocity_body = Eigen::Vector3d::Zero(); // (u, v, w) ground-relative, body axes [m/s]
  Eigen::Vector4d quaternion = Eigen::Vector4d(1, 0, 0, 0);  // (e0, e1, e2, e3), body -> NED
  Eigen::Vector3d rates_body = Eigen::Vector3d::Zero();    // (p, q, r) [rad/s]

  // Euler angles (roll phi, pitch theta, yaw psi from north clockwise) of the quaternion.
  Eigen::Vector3d euler() const;
  // Body -> NED rotation matrix.
  Eigen::Matrix3d rotation() const;
  void set_euler(double phi, double theta, double psi);
};

// Air data relative to the air mass.
struct AirData {
  double airspeed = 0.0;  // Va [m/s]
  double alpha = 0.0;     // angle of attack [rad]
  double beta = 0.0;      // sideslip [rad]
};

class FixedWingDynamics {
 public:
  explicit FixedWingDynamics(AircraftParams params);  // validates

  const AircraftParams& params() const { return params_; }

  // Air data for a ground-relative body velocity and the wind in body axes.
  static AirData air_data(const Eigen::Vector3d& velocity_body, const Eigen::Vector3d& wind_body);

  // Body-axis force [N] and moment [N m] (gravity included) at the given state.
  void forces_moments(const RigidBodyState& s, const ControlSurfaces& u, const Eigen::Vector3d& wind_body,
                      Eigen::Vector3d& force, Eigen::Vector3d& moment) const;

  // One RK4 step of length h with surfaces and wind held constant over the step.
  RigidBodyState step(const RigidBodyState& s, const ControlSurfaces& u, const Eigen::Vector3d& wind_body,
                      double h) const;

  // The 13 state derivatives in (p_ned, v_body, quaternion, rates) order.
  Eigen::Matrix<double, 13, 1> derivatives(const Eigen::Matrix<double, 13, 1>& x, const ControlSurfaces& u,
                                           const Eigen::Vector3d& wind_body) const;

  static Eigen::Matrix<double, 13, 1> pack(const RigidBodyState& s);
  static RigidBodyState unpack(const Eigen::Matrix<double, 13, 1>& x);

  // Lift coefficient with the book's sigmoid blend to a flat plate past alpha0 (eq. 4.9).
  double lift_coefficient(double alpha) const;
  // Drag coefficient, the book's quadratic polar (eq. 4.11).
  double drag_coefficient(double alpha) const;

 private:
  AircraftParams params_;
  double gamma_[9];  // the book's inertia combinations Gamma_0..Gamma_8 (eq. 3.13)
};

}  // namespace curvetrack::aircraft
