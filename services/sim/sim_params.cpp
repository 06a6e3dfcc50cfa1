#include "sim/sim_params.hpp"

#include <cmath>
#include <stdexcept>

#include "aircraft/fixed_wing_dynamics.hpp"
#include "aircraft/trim.hpp"
#include "names/names.hpp"

namespace curvetrack::sim {

namespace {

void add_noise(config::Schema& s, const std::string& key, const aircraft::SensorNoise& d, const std::string& unit,
               const std::string& what)
{
  s.add_double(key + ".white_std", d.white_std, unit, what + ": white noise 1-sigma").min(0.0);
  s.add_double(key + ".bias", d.bias, unit, what + ": constant bias");
  s.add_double(key + ".bias_std", d.bias_std, unit, what + ": 1-sigma of the bias drawn at each reset").min(0.0);
  s.add_double(key + ".bias_random_walk", d.bias_random_walk, unit + "/sqrt(s)", what + ": bias random walk").min(0.0);
}

aircraft::SensorNoise noise(const config::ParameterSet& p, const std::string& key)
{
  aircraft::SensorNoise n;
  n.white_std = p.get_double(key + ".white_std");
  n.bias = p.get_double(key + ".bias");
  n.bias_std = p.get_double(key + ".bias_std");
  n.bias_random_walk = p.get_double(key + ".bias_random_walk");
  return n;
}

void add_timing(config::Schema& s, const std::string& key, double rate, double latency, const std::string& what)
{
  s.add_double(key + ".rate", rate, "Hz", what + " sample rate (sampled at sim steps: at most 1/dt)").range(0.01, 1000.0);
  s.add_double(key + ".latency", latency, "s", what + " delivery latency after the measurement stamp").range(0.0, 5.0);
}

}  // namespace

config::Schema SimParams::schema()
{
  const SimParams d;
  config::Schema s("sim", "Simulated vehicles (kinematic or 6-DOF fixed wing), wind, sensors, lockstep /clock.");
  s.add_string("mode", "realtime", "realtime: wall clock; lockstep: step once the command for the step arrived")
      .one_of({"realtime", "lockstep"});
  s.add_string("model", "kinematic", "vehicle model: kinematic (46) or the 6-DOF Aerosonde with autopilot")
      .one_of({"kinematic", "fixed_wing"});
  s.add_double("dt", d.dt, "s", "sim step (command zero-order hold)").greater_than(0.0).max(1.0);
  s.add_string_list("vehicles", {}, "vehicle namespaces, e.g. [/uav1, /uav2]; empty: the node's namespace");
  s.add_int("seed", static_cast<std::int64_t>(d.seed), "",
            "seed of gusts and sensor noise (lockstep runs are a function of it)")
      .min(0);
  s.add_int("max_steps", static_cast<std::int64_t>(d.max_steps), "", "stop after this many steps (0: never)").min(0);
  s.add_double("duration", d.duration, "s", "stop at this sim time (0: never)").min(0.0);
  s.add_double("lockstep_timeout", d.lockstep_timeout, "s", "wall time to wait for a step's command").greater_than(0.0);
  s.add_double("startup_timeout", d.startup_timeout, "s",
               "lockstep: wall time to wait for each vehicle's command publisher (and sensor/state readers)")
      .min(0.0);
  s.add_double("realtime_factor", d.realtime_factor, "", "realtime: sim seconds per wall second")
      .greater_than(0.0)
      .max(1000.0);
  s.add_double("realtime_loop_from", d.realtime_loop_from, "s",
               "realtime: the summary's realtime_loop (latency, missed periods) counts the steps from this sim time on")
      .min(0.0);
  s.add_bool("publish_state", d.publish_state, "publish a perfect VehicleState on `state` from truth (no estimator)");
  s.add_bool("wait_for_truth_reader", d.wait_for_truth_reader,
             "lockstep: before the first step also wait for a sim/truth reader (recorders, tests)");
  s.add_bool("publish_sensors", d.publish_sensors, "publish sensors/gnss, sensors/imu, sensors/airspeed");
  s.add_double_list(
       "initial_poses",
       {d.initial_poses[0].pose.x, d.initial_poses[0].pose.y, d.initial_poses[0].pose.psi, d.initial_poses[0].airspeed},
       "m, m, rad, m/s", "start pose (x, y, psi, airspeed) for every vehicle, or 4 numbers per vehicle")
      .min_size(4);
  s.add_double("altitude", d.altitude, "m", "flight altitude (held by the fixed wing's autopilot)").range(0.0, 10000.0);
  s.add_double("box.v_min", d.box.v_min, "m/s", "actuator box: lowest airspeed command").greater_than(0.0);
  s.add_double("box.v_max", d.box.v_max, "m/s", "actuator box: highest airspeed command").greater_than(0.0);
  s.add_double("box.w_max", d.box.w_max, "rad/s", "actuator box: |heading-rate command| limit").greater_than(0.0);
  s.add_double_list("wind.steady", {d.steady_wind.x(), d.steady_wind.y()}, "m/s", "steady wind (east, north)")
      .size(2)
      .range(-40.0, 40.0);
  s.add_string("wind.gusts", "none", "Dryden gusts (low-altitude sets of Beard & McLain Table 4.1)")
      .one_of({"none", "light", "moderate"});
  s.add_double("kinematic.heading_rate_lag", d.heading_rate_lag, "s",
               "kinematic model: first-order lag of the flown heading rate behind u_w (0 = none, the paper's (46))")
      .range(0.0, 10.0);
  s.add_double("kinematic.airspeed_lag", d.airspeed_lag, "s",
               "kinematic model: first-order lag of the flown airspeed behind u_v (0 = none)")
      .range(0.0, 30.0);
  s.add_double("fixed_wing.integration_step", d.integration_step, "s", "fixed_wing RK4 step").greater_than(0.0).max(0.05);
  s.add_double("fixed_wing.mass", d.mass, "kg",
               "airframe mass; 0 = the published Aerosonde (13.5 kg); otherwise inertia scales with it")
      .range(0.0, 100.0);
  s.add_double("fixed_wing.airspeed_min", d.airspeed_min, "m/s",
               "autopilot stall protection: airspeed commands below are raised to this").greater_than(0.0);
  s.add_double("fixed_wing.airspeed_max", d.airspeed_max, "m/s",
               "autopilot: airspeed commands above are lowered to this")
      .greater_than(0.0);
  s.add_double("fixed_wing.design_airspeed", d.design_airspeed, "m/s",
               "trim speed at which the autopilot gains are designed").greater_than(0.0);
  add_timing(s, "gnss", d.gnss.rate, d.gnss.latency, "GNSS");
  add_noise(s, "gnss.position", d.gnss.position, "m", "GNSS horizontal position per axis");
  add_noise(s, "gnss.altitude", d.gnss.altitude, "m", "GNSS altitude");
  add_noise(s, "gnss.velocity", d.gnss.velocity, "m/s", "GNSS velocity per axis");
  add_timing(s, "imu", d.imu.rate, d.imu.latency, "IMU/AHRS");
  add_noise(s, "imu.heading", d.imu.heading, "rad", "AHRS heading");
  add_noise(s, "imu.attitude", d.imu.attitude, "rad", "AHRS roll and pitch");
  add_noise(s, "imu.yaw_rate", d.imu.yaw_rate, "rad/s", "yaw rate");
  add_timing(s, "airspeed", d.airspeed.rate, d.airspeed.latency, "airspeed");
  add_noise(s, "airspeed.airspeed", d.airspeed.airspeed, "m/s", "airspeed");
  s.add_double(
       "floor_altitude", d.floor_altitude, "m",
       "a vehicle at or below this altitude has crashed: it stops, sim/truth says so, diagnostics ERROR (ground: 0)")
      .range(-1000.0, 10000.0);
  s.add_bool("stop_when_all_crashed", d.stop_when_all_crashed, "end the run once every vehicle has crashed");
  s.add_string("wait_for_recorder", d.wait_for_recorder,
               "lockstep: before step 0 also wait until this node (e.g. recorder) reads every topic of the loop it "
               "records: its readers of the sim's topics matched, its others exist; \"\" = do not wait");
  s.add_string_list(
      "recorder_topics", d.recorder_topics,
      "with wait_for_recorder: the topics (relative to each vehicle's namespace) it must read before step 0");
  s.add_double("map_radius", d.map_radius, "m", "resets with |x| or |y| beyond this are refused").greater_than(0.0);
  s.add_double("max_wind", d.max_wind, "m/s", "SET_WIND beyond this speed is refused").greater_than(0.0);
  s.add_string("summary_file", d.summary_file, "also write the run summary (YAML) to this file");
  return s;
}

SimParams SimParams::from(const config::ParameterSet& p)
{
  SimParams r;
  r.mode = p.get_string("mode") == "lockstep" ? SimMode::kLockstep : SimMode::kRealtime;
  r.model = p.get_string("model") == "fixed_wing" ? VehicleModel::kFixedWing : VehicleModel::kKinematic;
  r.dt = p.get_double("dt");
  r.vehicles.clear();
  for (const std::string& v : p.get_string_list("vehicles")) {
    try {
      const std::string ns = names::normalize_namespace(v);
      for (const std::string& seen : r.vehicles)
        if (seen == ns) throw p.error("vehicles", "vehicle '" + ns + "' is listed twice");
      r.vehicles.push_back(ns);
    } catch (const names::NameError& e) {
      throw p.error("vehicles", std::string("bad vehicle namespace '") + v + "': " + e.what());
    }
  }
  r.seed = static_cast<std::uint64_t>(p.get_int("seed"));
  r.max_steps = static_cast<std::uint64_t>(p.get_int("max_steps"));
  r.duration = p.get_double("duration");
  r.lockstep_timeout = p.get_double("lockstep_timeout");
  r.startup_timeout = p.get_double("startup_timeout");
  r.realtime_factor = p.get_double("realtime_factor");
  r.realtime_loop_from = p.get_double("realtime_loop_from");
  r.publish_state = p.get_bool("publish_state");
  r.publish_sensors = p.get_bool("publish_sensors");
  r.wait_for_truth_reader = p.get_bool("wait_for_truth_reader");
  const std::vector<double>& poses = p.get_double_list("initial_poses");
  if (poses.size() % 4 != 0) throw p.error("initial_poses", "needs 4 numbers (x, y, psi, airspeed) per pose");
  r.initial_poses.clear();
  for (std::size_t i = 0; i + 3 < poses.size(); i += 4)
    r.initial_poses.push_back({{poses[i], poses[i + 1], poses[i + 2]}, poses[i + 3]});
  const std::size_t n_vehicles = r.vehicles.empty() ? 1 : r.vehicles.size();
  if (r.initial_poses.size() != 1 && r.initial_poses.size() != n_vehicles)
    throw p.error("initial_poses", "has " + std::to_string(r.initial_poses.size()) + " poses for " +
                                       std::to_string(n_vehicles) + " vehicles (give 1 or one per vehicle)");
  r.altitude = p.get_double("altitude");
  r.box.v_min = p.get_double("box.v_min");
  r.box.v_max = p.get_double("box.v_max");
  r.box.w_max = p.get_double("box.w_max");
  if (!r.box.validation_error().empty()) throw p.error("box.v_max", r.box.validation_error());
  const auto& wind = p.get_double_list("wind.steady");
  r.steady_wind = Eigen::Vector2d(wind[0], wind[1]);
  const std::string& gusts = p.get_string("wind.gusts");
  r.gusts = gusts == "light" ? GustLevel::kLight : gusts == "moderate" ? GustLevel::kModerate : GustLevel::kNone;
  r.heading_rate_lag = p.get_double("kinematic.heading_rate_lag");
  r.airspeed_lag = p.get_double("kinematic.airspeed_lag");
  r.integration_step = p.get_double("fixed_wing.integration_step");
  r.mass = p.get_double("fixed_wing.mass");
  if (r.mass != 0.0 && r.mass < 1.0) throw p.error("fixed_wing.mass", "must be 0 (published) or at least 1 kg");
  r.airspeed_min = p.get_double("fixed_wing.airspeed_min");
  r.airspeed_max = p.get_double("fixed_wing.airspeed_max");
  if (r.airspeed_max <= r.airspeed_min)
    throw p.error("fixed_wing.airspeed_max", "must be above fixed_wing.airspeed_min");
  r.design_airspeed = p.get_double("fixed_wing.design_airspeed");

  r.gnss.rate = p.get_double("gnss.rate");
  r.gnss.latency = p.get_double("gnss.latency");
  r.gnss.position = noise(p, "gnss.position");
  r.gnss.altitude = noise(p, "gnss.altitude");
  r.gnss.velocity = noise(p, "gnss.velocity");
  r.imu.rate = p.get_double("imu.rate");
  r.imu.latency = p.get_double("imu.latency");
  r.imu.heading = noise(p, "imu.heading");
  r.imu.attitude = noise(p, "imu.attitude");
  r.imu.yaw_rate = noise(p, "imu.yaw_rate");
  r.airspeed.rate = p.get_double("airspeed.rate");
  r.airspeed.latency = p.get_double("airspeed.latency");
  r.airspeed.airspeed = noise(p, "airspeed.airspeed");
  r.floor_altitude = p.get_double("floor_altitude");
  if (!(r.altitude > r.floor_altitude))
    throw p.error("floor_altitude",
                  "the flight altitude (" + config::format_double(r.altitude) + " m) must be above it");
  r.stop_when_all_crashed = p.get_bool("stop_when_all_crashed");
  r.wait_for_recorder = p.get_string("wait_for_recorder");
  if (!r.wait_for_recorder.empty() &&
      !names::node_name_error(r.wait_for_recorder.substr(r.wait_for_recorder.rfind('/') + 1)).empty())
    throw p.error("wait_for_recorder", "not a node name: '" + r.wait_for_recorder + "'");
  r.recorder_topics = p.get_string_list("recorder_topics");
  for (const std::string& t : r.recorder_topics)
    if (t.empty() || t.front() == '/')
      throw p.error("recorder_topics", "'" + t + "': give topics relative to the vehicle namespace");
  r.map_radius = p.get_double("map_radius");
  r.max_wind = p.get_double("max_wind");
  r.summary_file = p.get_string("summary_file");
  for (const InitialPose& start : r.initial_poses) {
    if (std::abs(start.pose.x) > r.map_radius || std::abs(start.pose.y) > r.map_radius)
      throw p.error("initial_poses", "a start pose lies outside map_radius");
    if (!(start.airspeed > 0.0)) throw p.error("initial_poses", "airspeed must be > 0");
  }
  if (r.integration_step > r.dt && r.model == VehicleModel::kFixedWing)
    throw p.error("fixed_wing.integration_step", "must not exceed dt");
  try {
    r.validate();
  } catch (const std::invalid_argument& e) {
    throw p.error("dt", e.what());
  }
  return r;
}

std::int64_t SimParams::dt_ns() const { return std::llround(dt * 1e9); }

void SimParams::validate() const
{
  if (!(std::isfinite(dt) && dt > 0.0 && dt <= 1.0)) throw std::invalid_argument("dt must be in (0, 1] s");
  if (initial_poses.empty()) throw std::invalid_argument("initial_poses must not be empty");
  const std::string why = box.validation_error();
  if (!why.empty()) throw std::invalid_argument("box: " + why);
  if (!steady_wind.allFinite()) throw std::invalid_argument("wind.steady must be finite");
  if (!(altitude > floor_altitude)) throw std::invalid_argument("altitude must be above floor_altitude");
  if (!(airspeed_max > airspeed_min)) throw std::invalid_argument("fixed_wing.airspeed_max must be above airspeed_min");
  gnss.validate();
  imu.validate();
  airspeed.validate();
}

const char* to_string(SimMode m) { return m == SimMode::kLockstep ? "lockstep" : "realtime"; }
const char* to_string(VehicleModel m) { return m == VehicleModel::kFixedWing ? "fixed_wing" : "kinematic"; }

std::optional<double> SimParams::slowest_level_trim_above_min() const
{
  if (model != VehicleModel::kFixedWing) return std::nullopt;
  const aircraft::FixedWingDynamics dynamics(airframe());
  if (aircraft::trim_level_flight(dynamics, airspeed_min).feasible) return std::nullopt;
  double slowest = airspeed_min;
  while (slowest < airspeed_max && !aircraft::trim_level_flight(dynamics, slowest).feasible) slowest += 0.1;
  return std::ceil(slowest * 10.0) / 10.0;
}

aircraft::AircraftParams SimParams::airframe() const
{
  aircraft::AircraftParams a = aircraft::aerosonde_2012();
  if (mass > 0.0) {
    const double ratio = mass / a.mass;
    a.mass = mass;
    a.Jx *= ratio;
    a.Jy *= ratio;
    a.Jz *= ratio;
    a.Jxz *= ratio;
  }
  return a;
}

}  // namespace curvetrack::sim
