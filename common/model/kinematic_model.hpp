// The kinematic fixed-wing model (46) of docs/algorithm.md section 1:
//   xdot = u_v cos(psi), ydot = u_v sin(psi), psidot = u_w,
// integrated by classic RK4 at a fixed step with the inputs held constant over the step
// (zero-order hold, as a digital controller applies them).
#pragma once

#include <Eigen/Core>

#include "core/planar_pose.hpp"

namespace curvetrack::model {

struct KinematicModelParams {
  // RK4 sub-steps per call of step(); the kinematics are smooth, so 1 is already accurate to
  // O(dt^5) per step. More only for very long control periods.
  int substeps = 1;

  // Throws std::invalid_argument when substeps < 1.
  void validate() const;
};

class KinematicModel {
 public:
  explicit KinematicModel(KinematicModelParams params = {});

  // Time derivative (xdot, ydot, psidot) at pose p under inputs (u_v, u_w).
  static Eigen::Vector3d derivative(const PlanarPose& p, double u_v, double u_w);

  // Advance p by dt [s] > 0 with (u_v, u_w) held. psi is kept continuous (not wrapped) so
  // the trajectory has no jumps; wrap where an angle error is needed.
  PlanarPose step(const PlanarPose& p, double u_v, double u_w, double dt) const;

 private:
  KinematicModelParams params_;
};

}  // namespace curvetrack::model
