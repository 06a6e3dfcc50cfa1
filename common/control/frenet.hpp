// Tracking error in the Frenet frame at the VTP and its dynamics (docs/algorithm.md section 3).
#pragma once

#include <Eigen/Core>

#include "core/planar_pose.hpp"
#include "path/path.hpp"

namespace curvetrack::control {

// x_e = (x_e along-track + ahead, y_e cross-track + left, psi_e in (-pi, pi]).
Eigen::Vector3d frenet_error(const PlanarPose& vehicle, const path::PathPoint& vtp);

// The pose that has error e with respect to vtp (the inverse of frenet_error; used to place a
// vehicle at a chosen initial error).
PlanarPose pose_from_error(const Eigen::Vector3d& e, const path::PathPoint& vtp);

// f_e(x_e) for a VTP moving at v_d on a path of curvature kappa_d: the drift of the error under
// the feed-forward-free part, i.e. x_e' = f_e + g_e u with u the total command.
//   f_e = (w_d y_e - v_d, -w_d x_e, -w_d),  w_d = v_d kappa_d.
Eigen::Vector3d error_drift(const Eigen::Vector3d& e, double v_d, double kappa_d);

// g_e(x_e) = [[cos psi_e, 0], [sin psi_e, 0], [0, 1]] — the only model knowledge the learner needs.
Eigen::Matrix<double, 3, 2> error_input_matrix(const Eigen::Vector3d& e);

// x_e' = f_e + g_e u for the total command u = (u_v, u_w).
Eigen::Vector3d error_rate(const Eigen::Vector3d& e, double v_d, double kappa_d, const Eigen::Vector2d& u);

}  // namespace curvetrack::control
