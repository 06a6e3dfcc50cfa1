#include "aircraft/fixed_wing_vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace curvetrack::aircraft {

void FixedWingConfig::validate() const
{
  aircraft.validate();
  autopilot.validate();
  turbulence.validate();
  if (!steady_wind_enu.allFinite()) throw std::invalid_argument("steady wind must be finite");
  const std::string why = box.validation_error();
  if (!why.empty()) throw std::invalid_argument("input box: " + why);
  if (!(std::isfinite(integration_step) && integration_step > 0 && integration_step <= 0.05))
    throw std::invalid_argument("integration_step must be in (0, 0.05] s");
}

namespace {
const FixedWingConfig& validated(const FixedWingConfig& c)
{
  c.validate();
  return c;
}
}  // namespace

FixedWingVehicle::FixedWingVehicle(FixedWingConfig config)
    : config_(validated(config)),
      model_(config_.aircraft),
      autopilot_(model_, config_.autopilot),
      gust_(config_.turbulence, config_.integration_step, config_.seed),
      limiter_(config_.box),
      steady_wind_ned_(enu_to_ned(config_.steady_wind_enu))
{
  reset(ResetState{});
}

void FixedWingVehicle::reset(const ResetState& state)
{
  const PlanarPose& pose = state.pose;
  if (!(std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(state.z) && std::isfinite(pose.psi) &&
        std::isfinite(state.airspeed)))
    throw std::invalid_argument("reset pose must be finite");
  const auto& ap = config_.autopilot;
  const double airspeed = std::min(ap.airspeed_max, std::max(ap.airspeed_min, state.airspeed));
  trim_ = trim_level_flight(model_, airspeed);
  if (!trim_.feasible) trim_ = trim_level_flight(model_, ap.design_airspeed);
  state_ = RigidBodyState{};
  state_.position_ned << pose.y, pose.x, -state.z;
  state_.set_euler(0.0, trim_.alpha, heading_enu_to_ned(pose.psi));
  const Eigen::Vector3d air_body(trim_.airspeed * std::cos(trim_.alpha), 0.0, trim_.airspeed * std::sin(trim_.alpha));
  state_.velocity_body = air_body + state_.rotation().transpose() * steady_wind_ned_;
  actual_ = trim_.surfaces;
  autopilot_.reset();
  // A new gust realisation per episode, still a pure function of (seed, reset count).
  gust_.reset(config_.seed + 0x9E3779B97F4A7C15ull * resets_++);
  altitude_command_ = state.z;
  time_ = 0.0;
  last_u_v_ = trim_.airspeed;
  last_u_w_ = 0.0;
}

Eigen::Vector3d FixedWingVehicle::wind_body() const
{
  return state_.rotation().transpose() * steady_wind_ned_ + gust_.current();
}

AirData FixedWingVehicle::air_data() const { return FixedWingDynamics::air_data(state_.velocity_body, wind_body()); }

void FixedWingVehicle::substep(const ControlSurfaces& commanded, double h)
{
  const auto& P = model_.params();
  ControlSurfaces sat;
  sat.elevator = std::clamp(commanded.elevator, -P.elevator_limit, P.elevator_limit);
  sat.aileron = std::clamp(commanded.aileron, -P.aileron_limit, P.aileron_limit);
  sat.rudder = std::clamp(commanded.rudder, -P.rudder_limit, P.rudder_limit);
  sat.throttle = std::clamp(commanded.throttle, 0.0, 1.0);
  const double ks = P.servo_time_constant > 0 ? 1.0 - std::exp(-h / P.servo_time_constant) : 1.0;
  const double kt = P.throttle_time_constant > 0 ? 1.0 - std::exp(-h / P.throttle_time_constant) : 1.0;
  actual_.elevator += ks * (sat.elevator - actual_.elevator);
  actual_.aileron += ks * (sat.aileron - actual_.aileron);
  actual_.rudder += ks * (sat.rudder - actual_.rudder);
  actual_.throttle += kt * (sat.throttle - actual_.throttle);
  state_ = model_.step(state_, actual_, wind_body(), h);
  gust_.step();
  time_ += h;
}

namespace {
int substeps(double dt, double h)
{
  if (!(std::isfinite(dt) && dt > 0)) throw std::invalid_argument("step dt must be finite and > 0");
  return std::max(1, static_cast<int>(std::lround(dt / h)));
}
}  // namespace

void FixedWingVehicle::step_open_loop(const ControlSurfaces& surfaces, double dt)
{
  const int n = substeps(dt, config_.integration_step);
  for (int i = 0; i < n; ++i) substep(surfaces, dt / n);
}

void FixedWingVehicle::step_autopilot(const AutopilotCommand& command, double dt)
{
  const int n = substeps(dt, config_.integration_step);
  const double h = dt / n;
  for (int i = 0; i < n; ++i) substep(autopilot_.update(state_, air_data(), command, h), h);
}

void FixedWingVehicle::step(double u_v, double u_w, double dt)
{
  const auto [v, w] = limiter_.apply(u_v, u_w);
  last_u_v_ = v;
  last_u_w_ = w;
  AutopilotCommand cmd;
  cmd.airspeed = v;
  cmd.turn_rate_ned = -w;  // ENU counter-clockwise + is NED clockwise -
  cmd.altitude = altitude_command_;
  step_autopilot(cmd, dt);
}

TruthState FixedWingVehicle::truth() const
{
  TruthState t;
  t.time = time_;
  const Eigen::Vector3d eul = state_.euler();
  const Eigen::Matrix3d R = state_.rotation();
  t.x = state_.position_ned(1);
  t.y = state_.position_ned(0);
  t.z = -state_.position_ned(2);
  t.psi = heading_ned_to_enu(eul(2));
  t.roll = eul(0);
  t.pitch = eul(1);
  const AirData air = air_data();
  t.airspeed = air.airspeed;
  const Eigen::Vector3d v_enu = ned_to_enu(R * state_.velocity_body);
  t.vx = v_enu(0);
  t.vy = v_enu(1);
  t.vz = v_enu(2);
  const double q = state_.rates_body(1), r = state_.rates_body(2);
  const double psi_dot_ned = (q * std::sin(eul(0)) + r * std::cos(eul(0))) / std::cos(eul(1));
  t.yaw_rate = -psi_dot_ned;
  const Eigen::Vector3d wind_enu = ned_to_enu(steady_wind_ned_ + R * gust_.current());
  t.wind_x = wind_enu(0);
  t.wind_y = wind_enu(1);
  t.wind_z = wind_enu(2);
  t.u_v = last_u_v_;
  t.u_w = last_u_w_;
  t.clipped_commands = limiter_.clipped();
  return t;
}

}  // namespace curvetrack::aircraft
