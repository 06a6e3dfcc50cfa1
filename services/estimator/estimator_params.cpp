#include "estimator/estimator_params.hpp"

#include <stdexcept>

namespace curvetrack::estimator {

namespace {
// Every EKF field once, so schema() and from() cannot drift apart.
template <class Fn>
void for_each_ekf_double(estimation::EkfParams& e, Fn&& fn)
{
  fn("ekf.q_position", e.q_position, "m^2/s", "process noise: unmodelled lateral motion");
  fn("ekf.q_heading", e.q_heading, "rad^2/s", "process noise: heading");
  fn("ekf.q_airspeed", e.q_airspeed, "m^2/s^3", "process noise: airspeed");
  fn("ekf.q_yaw_rate", e.q_yaw_rate, "rad^2/s^3", "process noise: yaw rate");
  fn("ekf.q_wind", e.q_wind, "m^2/s^3", "process noise: wind");
  fn("ekf.init_heading_std", e.init_heading_std, "rad", "initial heading 1-sigma without an IMU heading");
  fn("ekf.init_airspeed_std", e.init_airspeed_std, "m/s", "initial airspeed 1-sigma");
  fn("ekf.init_yaw_rate_std", e.init_yaw_rate_std, "rad/s", "initial yaw-rate 1-sigma");
  fn("ekf.init_wind_std", e.init_wind_std, "m/s", "initial wind 1-sigma");
  fn("ekf.min_position_std", e.min_position_std, "m", "floor on a GNSS position std");
  fn("ekf.min_velocity_std", e.min_velocity_std, "m/s", "floor on a GNSS velocity std");
  fn("ekf.min_heading_std", e.min_heading_std, "rad", "floor on an IMU heading std");
  fn("ekf.min_yaw_rate_std", e.min_yaw_rate_std, "rad/s", "floor on an IMU yaw-rate std");
  fn("ekf.min_airspeed_std", e.min_airspeed_std, "m/s", "floor on an airspeed std");
  fn("ekf.history_horizon", e.history_horizon, "s", "how late a measurement may be and still be fused");
  fn("ekf.max_predict_step", e.max_predict_step, "s", "prediction sub-step");
  fn("ekf.gnss_timeout", e.gnss_timeout, "s", "no accepted GNSS for this long: DEGRADED");
  fn("ekf.failed_position_std", e.failed_position_std, "m", "position 1-sigma beyond this: FAILED");
}
}  // namespace

config::Schema EstimatorParams::schema()
{
  const EstimatorParams defaults;
  config::Schema s("estimator", "EKF over GNSS, IMU and airspeed; publishes `state` with covariance and status.");
  s.add_string("publish_mode", "rate", "rate: at publish_rate; clock: once per /clock step (lockstep)")
      .one_of({"rate", "clock"});
  s.add_double("publish_rate", defaults.publish_rate, "Hz", "state rate in publish_mode rate").range(0.1, 1000.0);
  s.add_bool("reset_on_episode", defaults.reset_on_episode,
             "restart the filter when the sim announces an episode (sim/episode)");
  estimation::EkfParams d;
  for_each_ekf_double(d, [&](const char* key, double& v, const char* unit, const char* doc) {
    s.add_double(key, v, unit, doc).min(0.0);
  });
  s.add_bool("ekf.estimate_wind", d.estimate_wind, "estimate the wind (else pinned at 0)");
  s.add_double("ekf.gate_probability", d.gate_probability, "", "chi-square gate probability per update")
      .greater_than(0.0).less_than(1.0);
  s.add_int("ekf.max_consecutive_gnss_rejections", d.max_consecutive_gnss_rejections, "",
            "then re-initialise position at the fix").min(1);
  s.add_int("ekf.max_consecutive_imu_rejections", d.max_consecutive_imu_rejections, "",
            "IMU samples in a row with heading or yaw rate gated out, then re-initialise both at the sample")
      .range(1, 1e6);  // bounded so the cast to int cannot wrap
  return s;
}

EstimatorParams EstimatorParams::from(const config::ParameterSet& p)
{
  EstimatorParams r;
  r.publish_mode = p.get_string("publish_mode") == "clock" ? PublishMode::kClock : PublishMode::kRate;
  r.publish_rate = p.get_double("publish_rate");
  r.reset_on_episode = p.get_bool("reset_on_episode");
  r.use_sim_time = p.get_bool("use_sim_time");
  if (r.publish_mode == PublishMode::kClock && !r.use_sim_time)
    throw p.error("publish_mode", "'clock' needs use_sim_time: true (it publishes on /clock)");
  for_each_ekf_double(r.ekf, [&](const char* key, double& v, const char*, const char*) { v = p.get_double(key); });
  r.ekf.estimate_wind = p.get_bool("ekf.estimate_wind");
  r.ekf.gate_probability = p.get_double("ekf.gate_probability");
  r.ekf.max_consecutive_gnss_rejections = static_cast<int>(p.get_int("ekf.max_consecutive_gnss_rejections"));
  r.ekf.max_consecutive_imu_rejections = static_cast<int>(p.get_int("ekf.max_consecutive_imu_rejections"));
  try {
    r.ekf.validate();
  } catch (const std::invalid_argument& e) {
    throw p.error("ekf.max_predict_step", e.what());
  }
  return r;
}

}  // namespace curvetrack::estimator
