#include "sim/sim.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "aircraft/fixed_wing_vehicle.hpp"
#include "core/angles.hpp"
#include "sim/kinematic_vehicle.hpp"

namespace curvetrack::sim {

namespace {

// Independent streams per vehicle and per sensor from one seed (splitmix64 finaliser).
std::uint64_t mix(std::uint64_t seed, std::uint64_t a, std::uint64_t b)
{
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (a * 16 + b + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

aircraft::DrydenParams dryden(GustLevel g)
{
  switch (g) {
    case GustLevel::kLight: return aircraft::DrydenParams::low_altitude_light();
    case GustLevel::kModerate: return aircraft::DrydenParams::low_altitude_moderate();
    default: return aircraft::DrydenParams::none();
  }
}

bool finite(std::initializer_list<double> values)
{
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

struct Simulator::Vehicle {
  std::size_t index = 0;
  std::string name;
  std::unique_ptr<aircraft::SimulatedVehicle> model;
  aircraft::CommandLimiter limiter;
  aircraft::GnssSensor gnss;
  aircraft::ImuSensor imu;
  aircraft::AirspeedSensor airspeed;
  bool running = true;
  std::uint32_t episode = 0;
  std::uint64_t step = 0;
  double u_v = 0.0, u_w = 0.0;  // held over the current step (after the box)
  Eigen::Vector3d steady_wind = Eigen::Vector3d::Zero();
  GustLevel gusts = GustLevel::kNone;
  std::uint32_t gust_seed = 0;          // 0: derived from the sim seed
  GustLevel model_gusts = GustLevel::kNone;  // what `model` was built with
  std::uint32_t model_gust_seed = 0;
  std::optional<path::Path> path;
  std::uint32_t path_id = 0;
  double path_v_d = 0.0;
  std::vector<SimCommandData> pending;
  std::optional<EpisodeStartData> initial_episode;
  VehicleCounters counters;
  GroundState ground;
  bool crash_pending = false;  // crashed in the last step: its truth goes out once

  Vehicle(const SimParams& p, std::size_t i)
      : index(i), limiter(p.box), gnss(p.gnss, mix(p.seed, i, 1)), imu(p.imu, mix(p.seed, i, 2)),
        airspeed(p.airspeed, mix(p.seed, i, 3))
  {
  }
};

Simulator::Simulator(SimParams params) : params_(std::move(params))
{
  params_.validate();
  dt_ns_ = params_.dt_ns();
  if (params_.vehicles.empty()) params_.vehicles.push_back("/");
  if (params_.initial_poses.size() != 1 && params_.initial_poses.size() != params_.vehicles.size())
    throw std::invalid_argument("initial_poses: give one pose or one per vehicle");
  for (std::size_t i = 0; i < params_.vehicles.size(); ++i) {
    auto v = std::make_unique<Vehicle>(params_, i);
    v->name = params_.vehicles[i];
    v->steady_wind = Eigen::Vector3d(params_.steady_wind(0), params_.steady_wind(1), 0.0);
    v->gusts = v->model_gusts = params_.gusts;
    v->model = make_vehicle(i, v->gusts, 0);
    const InitialPose& ip = params_.initial_pose(i);
    reset_vehicle(*v, aircraft::ResetState{ip.pose, params_.altitude, ip.airspeed});
    --v->counters.resets;  // the start is not a reset
    // Episode 0 is announced too, so a late controller learns t0 and the start pose.
    EpisodeStartData e;
    e.stamp_ns = 0;
    e.vehicle = v->name;
    e.kind = static_cast<std::uint8_t>(CommandKind::kResetPose);
    e.x = ip.pose.x;
    e.y = ip.pose.y;
    e.psi = ip.pose.psi;
    v->initial_episode = e;
    vehicles_.push_back(std::move(v));
  }
}

Simulator::~Simulator() = default;

std::unique_ptr<aircraft::SimulatedVehicle> Simulator::make_vehicle(std::size_t index, GustLevel gusts,
                                                                     std::uint32_t seed) const
{
  const std::uint64_t gust_seed = seed != 0 ? seed : mix(params_.seed, index, 0);
  const Eigen::Vector3d wind(params_.steady_wind(0), params_.steady_wind(1), 0.0);
  if (params_.model == VehicleModel::kFixedWing) {
    aircraft::FixedWingConfig c;
    c.turbulence = dryden(gusts);
    c.steady_wind_enu = wind;
    // The sim's own limiter clips and counts first; the vehicle's box is the same one.
    c.box = params_.box;
    c.integration_step = params_.integration_step;
    c.seed = gust_seed;
    c.aircraft = params_.airframe();
    c.autopilot.airspeed_min = params_.airspeed_min;
    c.autopilot.design_airspeed = params_.design_airspeed;
    return std::make_unique<aircraft::FixedWingVehicle>(c);
  }
  KinematicVehicleConfig c;
  c.box = params_.box;
  c.turbulence = dryden(gusts);
  c.gust_step = std::min(params_.dt, 0.02);
  c.seed = gust_seed;
  c.steady_wind_enu = wind;
  c.heading_rate_lag = params_.heading_rate_lag;
  c.airspeed_lag = params_.airspeed_lag;
  return std::make_unique<KinematicVehicle>(c);
}

const std::string& Simulator::vehicle_name(std::size_t i) const { return vehicles_.at(i)->name; }

std::optional<std::size_t> Simulator::find_vehicle(const std::string& ns) const
{
  for (const auto& v : vehicles_)
    if (v->name == ns) return v->index;
  return std::nullopt;
}

bool Simulator::running(std::size_t i) const { return vehicles_.at(i)->running && !vehicles_.at(i)->ground.crashed; }
const GroundState& Simulator::ground(std::size_t i) const { return vehicles_.at(i)->ground; }

bool Simulator::all_crashed() const
{
  // Not before the crash is out: the step after it publishes the crashed truth (a run that ended
  // at the crash step never said so on sim/truth).
  for (const auto& v : vehicles_)
    if (!v->ground.crashed || v->crash_pending) return false;
  return !vehicles_.empty();
}
std::uint32_t Simulator::episode(std::size_t i) const { return vehicles_.at(i)->episode; }
VehicleCounters& Simulator::counters(std::size_t i) { return vehicles_.at(i)->counters; }
const VehicleCounters& Simulator::counters(std::size_t i) const { return vehicles_.at(i)->counters; }

aircraft::TruthState Simulator::truth(std::size_t i) const
{
  const Vehicle& v = *vehicles_.at(i);
  aircraft::TruthState t = v.model->truth();
  t.time = static_cast<double>(time_ns()) * 1e-9;
  t.clipped_commands = v.counters.clipped_commands;
  return t;
}

void Simulator::set_path(std::size_t i, std::uint32_t path_id, double v_d, path::Path path)
{
  Vehicle& v = *vehicles_.at(i);
  v.path = std::move(path);
  v.path_id = path_id;
  v.path_v_d = v_d;
}

std::string Simulator::validate(const SimCommandData& c, const Vehicle& v) const
{
  if (c.kind > static_cast<std::uint8_t>(CommandKind::kSetWind)) return "unknown kind " + std::to_string(c.kind);
  const auto kind = static_cast<CommandKind>(c.kind);
  auto on_map = [&](double x, double y) { return std::abs(x) <= params_.map_radius && std::abs(y) <= params_.map_radius; };
  switch (kind) {
    case CommandKind::kResetPose:
      if (!finite({c.x, c.y, c.psi, c.airspeed, c.s0})) return "non-finite field";
      if (!on_map(c.x, c.y)) return "reset off the map";
      if (c.airspeed < 0.0 || c.airspeed > 100.0) return "airspeed out of range";
      return "";
    case CommandKind::kResetFrenet: {
      if (!finite({c.s0, c.x_e, c.y_e, c.psi_e, c.airspeed})) return "non-finite field";
      if (!v.path) return "no path for a Frenet reset";
      if (c.path_id != 0 && c.path_id != v.path_id) return "unknown path_id";
      if (c.airspeed < 0.0 || c.airspeed > 100.0) return "airspeed out of range";
      const path::PathPoint vtp = v.path->at(c.s0);
      const double x = vtp.x + std::cos(vtp.psi) * c.x_e - std::sin(vtp.psi) * c.y_e;
      const double y = vtp.y + std::sin(vtp.psi) * c.x_e + std::cos(vtp.psi) * c.y_e;
      if (!on_map(x, y)) return "reset off the map";
      return "";
    }
    case CommandKind::kPause:
    case CommandKind::kResume: return "";
    case CommandKind::kSetWind:
      if (!finite({c.wind_x, c.wind_y})) return "non-finite field";
      if (std::hypot(c.wind_x, c.wind_y) > params_.max_wind) return "wind above max_wind";
      if (c.gusts > static_cast<std::uint8_t>(GustLevel::kModerate)) return "unknown gust level";
      return "";
  }
  return "unknown kind";
}

std::string Simulator::submit(const SimCommandData& cmd, std::size_t topic_vehicle)
{
  std::size_t target = topic_vehicle;
  std::string why;
  if (!cmd.vehicle.empty()) {
    const auto found = find_vehicle(cmd.vehicle);
    if (!found) why = "unknown vehicle";
    else target = *found;
  }
  if (why.empty() && target >= vehicles_.size()) why = "unknown vehicle";
  if (why.empty()) why = validate(cmd, *vehicles_[target]);
  if (!why.empty()) {
    ++rejections_[why];
    if (topic_vehicle < vehicles_.size()) ++vehicles_[topic_vehicle]->counters.rejected_sim_commands;
    return why;
  }
  vehicles_[target]->pending.push_back(cmd);
  return "";
}

void Simulator::reset_vehicle(Vehicle& v, const aircraft::ResetState& state)
{
  if (v.gusts != v.model_gusts || v.gust_seed != v.model_gust_seed) {
    v.model = make_vehicle(v.index, v.gusts, v.gust_seed);
    v.model_gusts = v.gusts;
    v.model_gust_seed = v.gust_seed;
  }
  v.model->set_steady_wind(v.steady_wind);
  v.model->reset(state);
  v.ground.crashed = false;  // a reset flies a crashed vehicle again (a new episode)
  v.crash_pending = false;
  const double t = static_cast<double>(time_ns()) * 1e-9;
  v.gnss.reset(t);
  v.imu.reset(t);
  v.airspeed.reset(t);
  v.step = 0;
  const aircraft::TruthState truth = v.model->truth();
  v.u_v = truth.u_v;
  v.u_w = truth.u_w;
  v.ground.min_z = v.counters.resets == 0 && v.counters.steps == 0 ? truth.z : std::min(v.ground.min_z, truth.z);
  ++v.counters.resets;
}

void Simulator::apply(Vehicle& v, const SimCommandData& c, std::vector<VehicleOutputs>& out)
{
  const auto kind = static_cast<CommandKind>(c.kind);
  if (kind == CommandKind::kPause) {
    v.running = false;
    return;
  }
  if (kind == CommandKind::kResume) {
    v.running = true;
    return;
  }
  if (kind == CommandKind::kSetWind) {
    // Steady wind now; a new gust level or seed from the next reset on (a new turbulence field
    // mid-flight would be a jump no real air does).
    v.steady_wind = Eigen::Vector3d(c.wind_x, c.wind_y, 0.0);
    v.model->set_steady_wind(v.steady_wind);
    v.gusts = static_cast<GustLevel>(c.gusts);
    v.gust_seed = c.seed;
    return;
  }
  aircraft::ResetState reset;
  reset.z = params_.altitude;
  PlanarPose& pose = reset.pose;
  EpisodeStartData e;
  e.stamp_ns = time_ns();
  e.vehicle = v.name;
  e.episode = c.episode;
  e.kind = c.kind;
  e.s0 = c.s0;
  e.x_e = c.x_e;
  e.y_e = c.y_e;
  e.psi_e = c.psi_e;
  if (kind == CommandKind::kResetPose) {
    pose.x = c.x;
    pose.y = c.y;
    pose.psi = c.psi;
    reset.airspeed = c.airspeed > 0.0 ? c.airspeed : params_.initial_pose(v.index).airspeed;
  } else {
    const path::PathPoint vtp = v.path->at(c.s0);
    pose.x = vtp.x + std::cos(vtp.psi) * c.x_e - std::sin(vtp.psi) * c.y_e;
    pose.y = vtp.y + std::sin(vtp.psi) * c.x_e + std::cos(vtp.psi) * c.y_e;
    pose.psi = wrap_angle(vtp.psi + c.psi_e);
    reset.airspeed = c.airspeed > 0.0   ? c.airspeed
                     : v.path_v_d > 0.0 ? v.path_v_d
                                        : params_.initial_pose(v.index).airspeed;
    e.path_id = v.path_id;
  }
  reset_vehicle(v, reset);
  v.episode = c.episode;
  v.running = true;
  e.x = pose.x;
  e.y = pose.y;
  e.psi = pose.psi;
  out[v.index].episode_start = e;
}

std::vector<VehicleOutputs> Simulator::begin_step()
{
  std::vector<VehicleOutputs> out(vehicles_.size());
  for (auto& vp : vehicles_) {
    Vehicle& v = *vp;
    VehicleOutputs& o = out[v.index];
    o.vehicle = v.index;
    if (v.initial_episode) {
      o.episode_start = v.initial_episode;
      v.initial_episode.reset();
    }
    std::vector<SimCommandData> pending;
    pending.swap(v.pending);
    for (const SimCommandData& c : pending) apply(v, c, out);
    o.running = v.running && !v.ground.crashed;
    o.episode = v.episode;
    o.step = v.step;
    if (v.crash_pending) {  // the state it crashed in, once; then nothing until a reset
      v.crash_pending = false;
      o.crashed_now = true;
      o.truth = truth(v.index);
    }
    if (!o.running) continue;
    o.truth = truth(v.index);
    const double t = o.truth.time;
    if (params_.publish_sensors) {
      v.gnss.observe(o.truth);
      v.imu.observe(o.truth);
      v.airspeed.observe(o.truth);
      o.gnss = v.gnss.take_released(t);
      o.imu = v.imu.take_released(t);
      o.airspeed = v.airspeed.take_released(t);
    }
  }
  return out;
}

void Simulator::set_command(std::size_t i, double u_v, double u_w)
{
  Vehicle& v = *vehicles_.at(i);
  const std::uint64_t clipped = v.limiter.clipped(), non_finite = v.limiter.non_finite();
  const auto [cv, cw] = v.limiter.apply(u_v, u_w);
  v.counters.clipped_commands += v.limiter.clipped() - clipped;
  v.counters.non_finite_commands += v.limiter.non_finite() - non_finite;
  if (!params_.airframe_holds(cv)) {
    if (v.counters.unflyable_commands++ == 0 && first_unflyable_.empty()) {
      std::ostringstream why;
      why << v.name << ": commanded airspeed " << cv << " m/s at t = " << static_cast<double>(time_ns()) * 1e-9
          << " s is outside what the airframe holds (fixed_wing.airspeed_min " << params_.airspeed_min
          << " to airspeed_max " << params_.airspeed_max << " m/s): its autopilot flies "
          << std::clamp(cv, params_.airspeed_min, params_.airspeed_max) << " m/s instead";
      first_unflyable_ = why.str();
    }
  }
  v.u_v = cv;
  v.u_w = cw;
}

void Simulator::end_step()
{
  for (auto& vp : vehicles_) {
    Vehicle& v = *vp;
    if (!v.running || v.ground.crashed) continue;
    v.model->step(v.u_v, v.u_w, params_.dt);
    ++v.step;
    ++v.counters.steps;
    const aircraft::TruthState t = v.model->truth();
    v.ground.min_z = std::min(v.ground.min_z, t.z);
    if (t.z <= params_.floor_altitude || !std::isfinite(t.z)) {
      v.ground.crashed = true;
      v.ground.crash_time = static_cast<double>(time_ns() + dt_ns_) * 1e-9;
      v.ground.crash_x = t.x;
      v.ground.crash_y = t.y;
      v.ground.crash_z = t.z;
      v.crash_pending = true;
      ++v.counters.crashes;
    }
  }
  ++k_;
}

}  // namespace curvetrack::sim
