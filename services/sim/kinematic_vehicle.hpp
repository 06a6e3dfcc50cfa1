// The kinematic model (46) behind the aircraft library's SimulatedVehicle interface: the training
// model as a sim vehicle. The command goes through the actuator box (clipped + counted), then
// RK4 of (46) with the command held; wind (steady + Dryden) drifts the vehicle over ground
// (x' = u_v cos psi + w_x, y' = u_v sin psi + w_y), so with no wind and no lags it is (46) exactly.
//
// Optional first-order lags stand in for a real airframe's inner loops (docs/aircraft.md, step
// responses: the 6-DOF fixed wing's heading-rate step rises 10-90 % in 0.61 s, its airspeed steps
// in 1.4-2.0 s, i.e. time constants of about 0.3 s and 0.6-0.9 s): the flown
// heading rate r and airspeed v follow the command as r' = (u_w - r) / tau_r, v' = (u_v - v) / tau_v,
// integrated exactly over each step with the command held; 0 = no lag (the paper's model).
#pragma once

#include <cstdint>
#include <optional>

#include "aircraft/simulated_vehicle.hpp"
#include "aircraft/wind.hpp"
#include "model/kinematic_model.hpp"

namespace curvetrack::sim {

struct KinematicVehicleConfig {
  InputBox box;
  aircraft::DrydenParams turbulence = aircraft::DrydenParams::none();
  double gust_step = 0.02;  // Dryden filter step [s]; step(dt) advances round(dt / gust_step) gust steps
  std::uint64_t seed = 1;
  Eigen::Vector3d steady_wind_enu = Eigen::Vector3d::Zero();
  double heading_rate_lag = 0.0;  // tau_r [s], 0 = none
  double airspeed_lag = 0.0;      // tau_v [s], 0 = none
};

class KinematicVehicle : public aircraft::SimulatedVehicle {
 public:
  explicit KinematicVehicle(KinematicVehicleConfig config = {});

  void reset(const aircraft::ResetState& state) override;
  void step(double u_v, double u_w, double dt) override;
  aircraft::TruthState truth() const override;
  void set_steady_wind(const Eigen::Vector3d& wind_enu) override { steady_wind_ = wind_enu; }

  const aircraft::CommandLimiter& limiter() const { return limiter_; }

 private:
  Eigen::Vector3d wind_enu() const;

  KinematicVehicleConfig config_;
  model::KinematicModel model_;
  aircraft::CommandLimiter limiter_;
  std::optional<aircraft::DrydenGust> gust_;
  Eigen::Vector3d steady_wind_;
  PlanarPose pose_;
  double z_ = 100.0;
  double time_ = 0.0;
  double u_v_ = 19.0, u_w_ = 0.0;  // the command flown over the last step (after the box)
  double v_ = 19.0, r_ = 0.0;      // airspeed and heading rate flown (= the command without lags)
  std::uint64_t resets_ = 0;
};

}  // namespace curvetrack::sim
