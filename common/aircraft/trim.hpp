// Trim: the wings-level, constant-altitude, constant-airspeed equilibrium of the 6-DOF model
// (Beard & McLain 2012, ch. 5.3 with gamma = 0, R = infinity).
#pragma once

#include <string>

#include "aircraft/fixed_wing_dynamics.hpp"

namespace curvetrack::aircraft {

struct TrimResult {
  bool converged = false;  // Newton met the tolerance
  bool feasible = false;   // converged with throttle in [0, 1], surfaces inside limits, alpha below stall
  double airspeed = 0.0;   // [m/s]
  double alpha = 0.0;      // = pitch in level flight [rad]
  ControlSurfaces surfaces;
  RigidBodyState state;    // heading north, at the origin
  double residual = 0.0;   // |(du, dw, dq)| at the solution
  int iterations = 0;
  std::string why_infeasible;
};

// Newton's method (finite-difference Jacobian) on (u_dot, w_dot, q_dot) = 0 over
// (alpha, elevator, throttle). Never throws for a hard airspeed: reports converged/feasible.
TrimResult trim_level_flight(const FixedWingDynamics& model, double airspeed);

}  // namespace curvetrack::aircraft
