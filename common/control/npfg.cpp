#include "control/npfg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/angles.hpp"

namespace curvetrack::control {

namespace {

constexpr double kEpsilon = 1e-6;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The track error at which the bearing turns fully towards the path: what the vehicle covers in
// one time constant (a floor keeps it finite when the ground speed is ~0).
double track_error_bound(double ground_speed, double time_constant)
{
  if (ground_speed > 1.0) return ground_speed * time_constant;
  return 0.5 * time_constant * (ground_speed * ground_speed + 1.0);
}

// 0 on the track: fly the tangent; pi/2 at the bound and beyond: fly straight at the path.
double look_ahead_angle(double normalized_track_error)
{
  const double d = normalized_track_error - 1.0;
  return 0.5 * kPi * d * d;
}

// How feasible a ground bearing is in this wind, smoothly in [0, 1] (1 = the airspeed beats the
// wind component across it with airspeed_buffer to spare; a head wind counts fully).
double bearing_feasibility(double wind_cross_bearing, double wind_dot_bearing, double airspeed, double wind_speed,
                           double buffer)
{
  const double across = wind_dot_bearing < 0.0 ? wind_speed : std::abs(wind_cross_bearing);
  const double s = std::sin(0.5 * kPi * std::clamp((airspeed - across) / buffer, 0.0, 1.0));
  return s * s;
}

bool bearing_is_feasible(double wind_cross_bearing, double wind_dot_bearing, double airspeed, double wind_speed)
{
  return std::abs(wind_cross_bearing) < airspeed && (wind_dot_bearing > 0.0 || wind_speed < airspeed);
}

// The part of the airspeed along the bearing once the cross wind is cancelled.
double airspeed_along_bearing(double airspeed, double wind_cross_bearing)
{
  return std::sqrt(std::max(airspeed * airspeed - wind_cross_bearing * wind_cross_bearing, 0.0));
}

// The air velocity whose sum with the wind points along the bearing.
Eigen::Vector2d solve_wind_triangle(double wind_cross_bearing, double airspeed_dot_bearing,
                                    const Eigen::Vector2d& bearing)
{
  const Eigen::Vector2d left(-bearing.y(), bearing.x());
  return airspeed_dot_bearing * bearing + wind_cross_bearing * left;
}

// The wind beats the airspeed: head into it as well as possible (mitigation, no run-away).
Eigen::Vector2d infeasible_air_velocity(const Eigen::Vector2d& wind, const Eigen::Vector2d& bearing, double wind_speed,
                                        double airspeed)
{
  const Eigen::Vector2d v = std::sqrt(std::max(wind_speed * wind_speed - airspeed * airspeed, 0.0)) * bearing - wind;
  const double n = v.norm();
  return n > kEpsilon ? Eigen::Vector2d(v / n * airspeed) : Eigen::Vector2d(airspeed * bearing);
}

Eigen::Vector2d reference_air_velocity(const Eigen::Vector2d& wind, const Eigen::Vector2d& bearing, double nominal,
                                       double maximum)
{
  const double wind_speed = wind.norm();
  const double wcb = cross(wind, bearing), wdb = wind.dot(bearing);
  if (bearing_is_feasible(wcb, wdb, nominal, wind_speed))
    return solve_wind_triangle(wcb, airspeed_along_bearing(nominal, wcb), bearing);
  if (bearing_is_feasible(wcb, wdb, maximum, wind_speed)) {
    // More airspeed makes it feasible: regulate the excess wind, but do not fly into a head wind
    // harder than needed to hold position (PX4's wind-excess regulation).
    if (wdb <= 0.0) return wind;
    return solve_wind_triangle(wcb, 0.0, bearing);
  }
  return infeasible_air_velocity(wind, bearing, wind_speed, maximum);
}

double wind_factor(double airspeed, double wind_speed)
{
  if (wind_speed > airspeed || airspeed < kEpsilon) return 2.0;
  return 2.0 * (1.0 - std::sqrt(1.0 - std::min(1.0, wind_speed / airspeed)));
}

}  // namespace

void NpfgParams::validate() const
{
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("npfg: ") + what);
  };
  need(std::isfinite(period) && period > 0.0, "period must be > 0 s");
  need(std::isfinite(damping) && damping > 0.0 && damping <= 1.0, "damping must be in (0, 1]");
  need(std::isfinite(roll_time_constant) && roll_time_constant >= 0.0, "roll_time_constant must be >= 0 s");
  need(std::isfinite(period_safety_factor) && period_safety_factor >= 1.0, "period_safety_factor must be >= 1");
  need(std::isfinite(airspeed_buffer) && airspeed_buffer > 0.0, "airspeed_buffer must be > 0 m/s");
  need(std::isfinite(min_radius) && min_radius > 0.0, "min_radius must be > 0 m");
}

NpfgOutput npfg_guidance(const NpfgInput& in, const NpfgParams& p)
{
  NpfgOutput out;
  const Eigen::Vector2d& t = in.path_tangent;
  const double ground_speed = in.ground_velocity.norm();
  const Eigen::Vector2d air_velocity = in.ground_velocity - in.wind;
  const double airspeed = air_velocity.norm();
  const double wind_speed = in.wind.norm();
  const double abs_error = std::abs(in.track_error);

  // Feasibility of flying the tangent itself (the track at the nearest point).
  const double wind_cross_tangent = cross(in.wind, t), wind_dot_tangent = in.wind.dot(t);
  const double feas_on_track =
      bearing_feasibility(wind_cross_tangent, wind_dot_tangent, airspeed, wind_speed, p.airspeed_buffer);

  // Period: at least what the roll loop can follow; at most what keeps the track in a curve in wind.
  double period = p.period;
  if (p.period_lower_bound && p.roll_time_constant > 0.0) {
    const double air_turn_rate = std::abs(in.curvature * airspeed);
    const double wf = wind_factor(airspeed, wind_speed);
    const double straight = kPi * p.roll_time_constant / p.damping;
    double lower = straight;
    if (air_turn_rate * wf >= kEpsilon && p.damping >= 0.5)
      lower = 4.0 * kPi * p.roll_time_constant * p.damping * feas_on_track + (1.0 - feas_on_track) * straight;
    period = std::max(lower * p.period_safety_factor, period);
    if (p.period_upper_bound && air_turn_rate * wf * feas_on_track > kEpsilon) {
      const double upper = 4.0 * kPi * p.damping / (air_turn_rate * wf * feas_on_track);
      if (period > upper) {
        const double adapted = std::max(lower * p.period_safety_factor, upper);
        // Ramp the adapted period in as the track gets close (proximity with the unadapted period).
        const double bound = track_error_bound(ground_speed, period * p.damping);
        const double proximity = std::pow(std::sin(look_ahead_angle(std::clamp(abs_error / bound, 0.0, 1.0))), 2);
        period = adapted * proximity + (1.0 - proximity) * period;
      }
    }
  }
  out.adapted_period = period;
  const double p_gain = 4.0 * kPi * p.damping / period;
  const double time_constant = period * p.damping;

  // Look-ahead bearing from the track error.
  out.track_error_bound = track_error_bound(ground_speed, time_constant);
  const double normalized = std::clamp(abs_error / out.track_error_bound, 0.0, 1.0);
  const double look_ahead = look_ahead_angle(normalized);
  const Eigen::Vector2d left(-t.y(), t.x());
  const Eigen::Vector2d towards_path = in.track_error > 0.0 ? Eigen::Vector2d(-left) : left;
  out.bearing = std::cos(look_ahead) * towards_path + std::sin(look_ahead) * t;
  out.track_proximity = std::pow(std::sin(look_ahead), 2);

  const double wind_cross_bearing = cross(in.wind, out.bearing), wind_dot_bearing = in.wind.dot(out.bearing);
  out.feasibility = bearing_feasibility(wind_cross_bearing, wind_dot_bearing, airspeed, wind_speed, p.airspeed_buffer);
  const double feas_combined = out.feasibility * feas_on_track;

  const Eigen::Vector2d air_velocity_ref =
      reference_air_velocity(in.wind, out.bearing, in.airspeed_nominal, in.airspeed_max);
  out.airspeed_reference = air_velocity_ref.norm();

  // Turn the air velocity onto the reference: bounded at 90 deg of heading error and beyond.
  double lateral = 0.0;
  if (air_velocity.dot(air_velocity_ref) < 0.0)
    lateral = p_gain * (cross(air_velocity, air_velocity_ref) < 0.0 ? -airspeed : airspeed);
  else if (out.airspeed_reference > kEpsilon)
    lateral = p_gain * cross(air_velocity, air_velocity_ref) / out.airspeed_reference;

  // Curvature feed-forward at the nearest point, as if on track with no angular error, in the air
  // mass (the wind changes the ground-track turn rate a given bank gives).
  const double denom = std::max(1.0 - in.curvature * in.track_error, std::abs(in.curvature) * p.min_radius);
  const double path_frame_curvature = denom > 0.0 ? in.curvature / denom : 0.0;
  const double tangent_ground_speed = std::max(in.ground_velocity.dot(t), 0.0);
  const double speed_ratio =
      1.0 + wind_dot_tangent / std::max(airspeed_along_bearing(airspeed, wind_cross_tangent), kEpsilon);
  const double feedforward = airspeed * speed_ratio * path_frame_curvature * tangent_ground_speed;

  out.lateral_acceleration = lateral + feas_combined * out.track_proximity * feedforward;
  return out;
}

}  // namespace curvetrack::control
