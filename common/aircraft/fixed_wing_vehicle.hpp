// The 6-DOF Aerosonde flown by the successive-loop-closure autopilot, in steady wind plus Dryden
// gusts, behind the SimulatedVehicle interface. A command (u_v, u_w) goes through the actuator box
// (clipped + counted) to the autopilot as (airspeed, turn rate); altitude is held at the reset
// pose's z. Integration: RK4 at integration_step; step(dt) takes round(dt / integration_step)
// sub-steps (autopilot, servos and gusts advance at every sub-step).
#pragma once

#include <cstdint>
#include <memory>

#include "aircraft/autopilot.hpp"
#include "aircraft/fixed_wing_dynamics.hpp"
#include "aircraft/frames.hpp"
#include "aircraft/simulated_vehicle.hpp"
#include "aircraft/wind.hpp"

namespace curvetrack::aircraft {

struct FixedWingConfig {
  AircraftParams aircraft = aerosonde_2012();
  AutopilotParams autopilot;
  DrydenParams turbulence = DrydenParams::none();
  Eigen::Vector3d steady_wind_enu = Eigen::Vector3d::Zero();  // [m/s]
  InputBox box;
  double integration_step = 0.01;  // [s]
  std::uint64_t seed = 1;          // gusts

  void validate() const;  // throws std::invalid_argument
};

class FixedWingVehicle : public SimulatedVehicle {
 public:
  explicit FixedWingVehicle(FixedWingConfig config = {});

  void reset(const ResetState& state) override;
  void step(double u_v, double u_w, double dt) override;
  TruthState truth() const override;
  void set_steady_wind(const Eigen::Vector3d& wind_enu) override { steady_wind_ned_ = enu_to_ned(wind_enu); }

  // Bypass the command path (tests, trim checks): fly these surfaces open loop for dt.
  void step_open_loop(const ControlSurfaces& surfaces, double dt);
  // Fly the autopilot with a full command (e.g. a bank angle instead of a turn rate).
  void step_autopilot(const AutopilotCommand& command, double dt);

  const RigidBodyState& rigid_body() const { return state_; }
  AirData air_data() const;
  const ControlSurfaces& surfaces() const { return actual_; }
  const Autopilot& autopilot() const { return autopilot_; }
  const FixedWingDynamics& model() const { return model_; }
  const CommandLimiter& limiter() const { return limiter_; }
  const TrimResult& reset_trim() const { return trim_; }
  double time() const { return time_; }

 private:
  Eigen::Vector3d wind_body() const;
  void substep(const ControlSurfaces& commanded, double h);

  FixedWingConfig config_;
  FixedWingDynamics model_;
  Autopilot autopilot_;
  DrydenGust gust_;
  CommandLimiter limiter_;
  RigidBodyState state_;
  ControlSurfaces actual_;  // after servo lag and saturation
  TrimResult trim_;
  Eigen::Vector3d steady_wind_ned_ = Eigen::Vector3d::Zero();
  double altitude_command_ = 100.0;
  double time_ = 0.0;
  double last_u_v_ = 0.0, last_u_w_ = 0.0;
  std::uint64_t resets_ = 0;
};

}  // namespace curvetrack::aircraft
