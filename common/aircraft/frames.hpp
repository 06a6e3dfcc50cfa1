// ENU (project) <-> NED (Beard & McLain) conversions. Heading: psi_ENU is from east
// counter-clockwise, psi_NED from north clockwise, so psi_ENU = pi/2 - psi_NED and their rates
// have opposite signs. Roll and pitch mean the same in both (body FRD).
#pragma once

#include <Eigen/Core>

#include "core/angles.hpp"

namespace curvetrack::aircraft {

inline Eigen::Vector3d enu_to_ned(const Eigen::Vector3d& v) { return {v(1), v(0), -v(2)}; }
inline Eigen::Vector3d ned_to_enu(const Eigen::Vector3d& v) { return {v(1), v(0), -v(2)}; }
inline double heading_ned_to_enu(double psi_ned) { return wrap_angle(0.5 * kPi - psi_ned); }
inline double heading_enu_to_ned(double psi_enu) { return wrap_angle(0.5 * kPi - psi_enu); }

}  // namespace curvetrack::aircraft
