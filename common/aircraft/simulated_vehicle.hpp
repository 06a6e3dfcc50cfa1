// The vehicle interface the sim service holds: the 6-DOF fixed wing (fixed_wing_vehicle.hpp) or
// the kinematic model (46) behind an adapter. Everything here is in the project's ENU frame
// (x east, y north, z up; psi from +x counter-clockwise), see idl/SimTruth.idl.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <utility>

#include "core/input_box.hpp"
#include "core/planar_pose.hpp"

namespace curvetrack::aircraft {

// Where a reset puts the vehicle: in level, unaccelerated flight at this pose, altitude and airspeed.
struct ResetState {
  PlanarPose pose;         // east, north [m], heading [rad]
  double z = 100.0;        // up [m]; the fixed wing then holds this altitude
  double airspeed = 19.0;  // [m/s]; the fixed wing trims at it, clamped to its autopilot's [airspeed_min, airspeed_max]
};

// Field for field the content of idl/SimTruth.idl (the service adds header and step).
struct TruthState {
  double time = 0.0;  // sim time since the last reset [s]
  double x = 0.0, y = 0.0, z = 0.0;
  double psi = 0.0;       // (-pi, pi]
  double roll = 0.0;      // + = right wing down
  double pitch = 0.0;     // + = nose up
  double airspeed = 0.0;  // true airspeed [m/s]
  double vx = 0.0, vy = 0.0, vz = 0.0;  // ground velocity ENU [m/s]
  double yaw_rate = 0.0;  // d(psi)/dt, ENU (+ = counter-clockwise) [rad/s]
  double wind_x = 0.0, wind_y = 0.0, wind_z = 0.0;  // steady + gust, ENU [m/s]
  double u_v = 0.0, u_w = 0.0;  // command applied over the last step, after clipping
  std::uint64_t clipped_commands = 0;
};

class SimulatedVehicle {
 public:
  virtual ~SimulatedVehicle() = default;
  virtual void reset(const ResetState& state) = 0;
  // Applies the command (u_v airspeed [m/s], u_w heading rate ENU [rad/s]) for dt seconds.
  virtual void step(double u_v, double u_w, double dt) = 0;
  virtual TruthState truth() const = 0;
  // Steady wind, ENU [m/s]; gusts (if any) come on top.
  virtual void set_steady_wind(const Eigen::Vector3d& wind_enu) = 0;
};

// The actuator box of the sim: a command outside the configured InputBox is clipped and
// counted, never flown silently. A non-finite command is replaced by the last valid one and
// counted separately.
class CommandLimiter {
 public:
  explicit CommandLimiter(InputBox box = {}) : box_(box)
  {
    const std::string why = box_.validation_error();
    if (!why.empty()) throw std::invalid_argument("input box: " + why);
    last_ = {0.5 * (box_.v_min + box_.v_max), 0.0};
  }

  std::pair<double, double> apply(double u_v, double u_w)
  {
    if (!std::isfinite(u_v) || !std::isfinite(u_w)) {
      ++non_finite_;
      return last_;
    }
    if (!box_.contains(u_v, u_w)) {
      ++clipped_;
      u_v = std::min(box_.v_max, std::max(box_.v_min, u_v));
      u_w = std::min(box_.w_max, std::max(-box_.w_max, u_w));
    }
    last_ = {u_v, u_w};
    return last_;
  }

  const InputBox& box() const { return box_; }
  std::uint64_t clipped() const { return clipped_; }
  std::uint64_t non_finite() const { return non_finite_; }
  void reset_counters() { clipped_ = non_finite_ = 0; }

 private:
  InputBox box_;
  std::pair<double, double> last_;
  std::uint64_t clipped_ = 0, non_finite_ = 0;
};

}  // namespace curvetrack::aircraft
