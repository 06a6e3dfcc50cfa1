// The error a law sees, led over the inner loop's lag (controller `lag_lead`; beyond the paper,
// docs/method.md "The lag lead").
//
// The paper's error dynamics (frenet.hpp) take the heading rate to be the command u_w. The 6-DOF
// airframe's autopilot follows u_w with a lag close to first order, r' = (u_w - r) / tau, so a law
// designed for x_e' = f_e + g_e u acts on a plant whose g_e is not the one it assumed. The led
// heading z = psi + tau r obeys z' = r + tau r' = u_w exactly: in z the heading channel is again the
// integrator the law was made for, and the position led by tau along the ground velocity follows
// the same kinematics to first order in tau. The target point is led by the same horizon (it keeps
// moving meanwhile), so the led error is the one the vehicle will have in tau if its heading rate
// settles where it is heading.
#pragma once

#include <Eigen/Core>

#include "control/frenet.hpp"

namespace curvetrack::control {

struct LedMotion {
  PlanarPose pose;                                            // led pose [m, m, rad]
  Eigen::Vector2d ground_velocity = Eigen::Vector2d::Zero();  // led ground velocity (ENU) [m/s]
};

// The pose and ground velocity `horizon` [s] ahead, the heading turning at `heading_rate` [rad/s]
// meanwhile: psi + r h, position + h v_g along the course at mid-horizon. horizon = 0 gives the
// input back. Non-finite rates or velocities count as zero (the estimator does not know them yet).
// Throws std::invalid_argument for a negative or non-finite horizon.
LedMotion lead_motion(const PlanarPose& pose, const Eigen::Vector2d& ground_velocity, double heading_rate,
                      double horizon);

}  // namespace curvetrack::control
