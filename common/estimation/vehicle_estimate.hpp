// The vehicle's estimated state at one time: what the estimator publishes (idl/VehicleState.idl)
// and what the controller flies on. One value, converted from and to the message once, at the
// node boundaries (estimation/vehicle_state_message.hpp); the logic classes never see the message.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "core/planar_pose.hpp"
#include "estimation/tracking_ekf.hpp"

namespace curvetrack::estimation {

struct VehicleEstimate {
  std::int64_t stamp_ns = 0;  // the time it holds for [ns], in the estimator's clock (sim time in lockstep)
  PlanarPose pose;            // x east, y north [m], psi heading [rad]
  double v = 0.0;             // airspeed [m/s]
  double psi_rate = 0.0;      // heading rate [rad/s]
  Eigen::Vector2d wind = Eigen::Vector2d::Zero();                                      // east, north [m/s]
  double course = 0.0;                                                                 // of the ground velocity [rad]
  double ground_speed = 0.0;                                                           // [m/s]
  std::array<double, static_cast<std::size_t>(kStateSize) * kStateSize> covariance{};  // row-major, of the EKF state
  EstimateStatus status = EstimateStatus::kInitializing;

  double stamp_seconds() const { return static_cast<double>(stamp_ns) * 1e-9; }
};

}  // namespace curvetrack::estimation
