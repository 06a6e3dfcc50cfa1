// curvetrack-offline fly: one flight of the services' loop (sim, estimator, controller) in one
// process, with the flight metrics of a sweep row (flight_metrics.hpp).
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "config/params_file.hpp"
#include "controller/controller_params.hpp"
#include "core/angles.hpp"
#include "learning/policy_file.hpp"
#include "mission_planner/mission_planner.hpp"
#include "offline/flight_loop.hpp"
#include "offline/flight_metrics.hpp"
#include "offline/fly_command.hpp"

namespace curvetrack::offline {

namespace {

sim::GustLevel gust_option(const Options& o)
{
  const std::string g = o.text("gusts", "none");
  if (g == "none") return sim::GustLevel::kNone;
  if (g == "light") return sim::GustLevel::kLight;
  if (g == "moderate") return sim::GustLevel::kModerate;
  throw UsageError("--gusts: expected none, light or moderate, got '" + g + "'");
}

// A service's parameters as its command line would give them: the params file of --<which>-params,
// then the key:=value overrides of --<which>-set (separated by ';').
template <class P>
P params_from(const Options& o, const std::string& which, const std::string& node)
{
  config::ParameterSet set(P::schema());
  if (o.has(which + "-params")) config::apply_params_file(o.text(which + "-params"), node, set);
  if (o.has(which + "-set")) {
    std::string all = o.text(which + "-set");
    std::size_t from = 0;
    while (from <= all.size()) {
      const std::size_t end = std::min(all.find(';', from), all.size());
      const std::string one = all.substr(from, end - from);
      if (!one.empty()) config::apply_override(one, set);
      from = end + 1;
    }
  }
  return P::from(set);
}

}  // namespace

const char* const kFlyOptions[] = {
    "path",           "controller", "policy", "sim-params", "sim-set", "controller-params",
    "controller-set", "box",        "vd",     "wind",       "gusts",   "seed",
    "duration",       "start",      "state",  "model",      "csv",     nullptr};

FlightSpec flight_spec_from(const Options& o)
{
  FlightSpec spec;
  spec.sim = params_from<sim::SimParams>(o, "sim", "/uav1/sim");
  spec.sim.model =
      o.text("model", "fixed_wing") == "kinematic" ? sim::VehicleModel::kKinematic : sim::VehicleModel::kFixedWing;
  spec.controller = params_from<controller::ControllerParams>(o, "controller", "/uav1/controller");
  if (o.has("controller")) {
    try {
      spec.controller.kind = control::parse_controller_kind(o.text("controller"));
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--controller: ") + e.what());
    }
  }
  spec.controller.policy_file.clear();
  if (o.has("policy")) {
    if (spec.controller.kind != control::ControllerKind::kIrl)
      throw UsageError("--policy only goes with --controller irl");
    spec.policy = learning::load_policy_file(o.text("policy"));
  }
  const std::vector<double> b = o.has("box") ? o.numbers("box", 3) : std::vector<double>{10.0, 18.0, 0.6};
  spec.sim.box = InputBox{b[0], b[1], b[2]};
  if (const std::string why = spec.sim.box.validation_error(); !why.empty()) throw UsageError("--box: " + why);
  mission_planner::MissionPlanner planner(spec.sim.box, o.number("vd", 0.0));
  const mission_planner::Outcome loaded = planner.load_file(o.text("path"));
  if (!loaded.accepted) throw UsageError("--path: " + loaded.error);
  spec.path = mission_planner::to_path_message(*planner.current(), 5.0);
  const std::vector<double> wind = o.has("wind") ? o.numbers("wind", 2) : std::vector<double>{0.0, 0.0};
  spec.sim.steady_wind = Eigen::Vector2d(wind[0], wind[1]);
  spec.sim.gusts = gust_option(o);
  spec.sim.seed = static_cast<std::uint64_t>(o.integer("seed", 7));
  spec.sim.duration = o.number("duration", 200.0);
  const std::vector<double> start = o.has("start") ? o.numbers("start", 2) : std::vector<double>{30.0, 0.5};
  const path::PathPoint p0 = planner.current()->path.at(0.0);
  sim::InitialPose pose;
  pose.pose.x = p0.x - start[0] * std::sin(p0.psi);
  pose.pose.y = p0.y + start[0] * std::cos(p0.psi);
  pose.pose.psi = wrap_angle(p0.psi + start[1]);
  pose.airspeed = planner.current()->v_d;
  spec.sim.initial_poses = {pose};
  spec.perfect_state = o.text("state", "ekf") == "perfect";
  return spec;
}

int run_fly(const Options& o, std::ostream& out)
{
  FlightSpec spec = flight_spec_from(o);
  const InputBox box = spec.sim.box;
  FlightLoop loop(std::move(spec));
  FlightRecorder rec(loop.path(), box);
  loop.run([&](const FlightStep& s) { rec.add(s); });
  const FlightMetrics m = rec.metrics();
  out << std::setprecision(4) << "y_e_rmse_20 " << m.y_e_rmse_20 << "\npsi_e_rmse_20 " << m.psi_e_rmse_20
      << "\nmax_abs_y_e_20 " << m.max_abs_y_e_20 << "\npath_distance_rmse_20 " << m.path_distance_rmse_20
      << "\nx_e_rmse_20 " << m.x_e_rmse_20 << "\nu_w_saturated_fraction_20 " << m.u_w_saturated_fraction_20
      << "\nu_w_total_variation_per_s " << m.u_w_total_variation_per_s << "\ncost_J " << m.cost_J
      << "\ncommands_outside_box " << m.commands_outside_box << "\nconverge_time " << m.converge_time << "\nmin_z "
      << m.min_z << "\n";
  if (o.has("csv")) {
    std::ofstream f(o.text("csv"));
    rec.write_csv(f);
  }
  return 0;
}

}  // namespace curvetrack::offline
