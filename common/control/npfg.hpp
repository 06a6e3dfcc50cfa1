// Nonlinear path-following guidance (NPFG) with bearing feasibility in wind, after
// T. Stastny and R. Siegwart, "On Flying Backwards: Preventing Run-away of Small, Low-speed,
// Fixed-wing UAVs in Strong Winds", IROS 2019 (arXiv:1908.01381), and T. Stastny's thesis (ETH
// Zurich, 2020, Paper III) — the guidance that replaced L1 in PX4 1.14 (src/lib/npfg). Written here
// from the paper and PX4's documented behaviour, in this project's frame (ENU, angles from +x
// counter-clockwise, + = left) and double precision.
//
// It follows the *path* (the nearest point), not a time-parameterised target:
//   * a look-ahead bearing that turns from the path normal (far away) to the tangent (on track) as
//     the track error shrinks inside the ground-speed-dependent bound v_g T (T = period x damping);
//   * the air-velocity reference that flies that bearing over ground, solving the wind triangle
//     at the nominal airspeed (or more, up to the maximum, when the wind makes the bearing
//     infeasible: bearing feasibility in [0, 1], zero when |wind| exceeds the airspeed);
//   * a lateral acceleration p (v_a x v_ref) / |v_ref| (p = 4 pi damping / period), plus the
//     curvature feed-forward at the nearest point (wind-aware), ramped in by track proximity and
//     by feasibility;
//   * the period lower bound that keeps the loop stable for the autopilot's roll time constant, and
//     the upper bound that keeps track on a curved path in wind (both as PX4 enables by default).
// Pure functions of the inputs (no state), allocation-free.
#pragma once

#include <Eigen/Core>

namespace curvetrack::control {

struct NpfgParams {
  double period = 10.0;               // nominal L1-like period [s] (PX4 NPFG_PERIOD)
  double damping = 0.7071;            // damping ratio (NPFG_DAMPING)
  double roll_time_constant = 0.5;    // autopilot roll response [s] (NPFG_ROLL_TC); 0: no lower bound
  double period_safety_factor = 1.5;  // on the lower bound (NPFG_PERIOD_SF)
  bool period_lower_bound = true;     // NPFG_LB_PERIOD
  bool period_upper_bound = true;     // NPFG_UB_PERIOD
  double airspeed_buffer = 1.5;       // feasibility transition width [m/s]
  double min_radius = 0.5;            // smallest effective path radius [m]
  void validate() const;              // throws std::invalid_argument naming the field
};

struct NpfgInput {
  Eigen::Vector2d ground_velocity = Eigen::Vector2d::Zero();  // ENU [m/s]
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();             // ENU [m/s]
  Eigen::Vector2d path_tangent = Eigen::Vector2d::UnitX();    // unit tangent at the nearest point
  double track_error = 0.0;        // signed distance to the nearest point, + = left of the path [m]
  double curvature = 0.0;          // signed path curvature there, + = turning left [1/m]
  double airspeed_nominal = 15.0;  // airspeed the bearing is flown at [m/s]
  double airspeed_max = 18.0;      // most the wind-excess logic may ask for [m/s]
};

struct NpfgOutput {
  double lateral_acceleration = 0.0;                   // + = to the left [m/s^2]
  double airspeed_reference = 0.0;                     // [m/s], nominal unless the wind makes the bearing infeasible
  Eigen::Vector2d bearing = Eigen::Vector2d::UnitX();  // unit ground-track direction commanded
  double feasibility = 1.0;                            // of that bearing, [0, 1]
  double track_proximity = 0.0;                        // [0, 1]: 1 on the track
  double adapted_period = 0.0;                         // [s]
  double track_error_bound = 0.0;                      // [m]
};

NpfgOutput npfg_guidance(const NpfgInput& in, const NpfgParams& params);

}  // namespace curvetrack::control
