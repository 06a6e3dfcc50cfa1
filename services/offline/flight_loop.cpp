#include "offline/flight_loop.hpp"

#include <cmath>
#include <stdexcept>

#include "estimation/vehicle_state_message.hpp"
#include "estimator/estimator_messages.hpp"
#include "path/path_message.hpp"
#include "sim/sim_messages.hpp"

namespace curvetrack::offline {

namespace msg = curvetrack_msgs::msg;

namespace {

sim::SimParams one_vehicle(sim::SimParams p)
{
  if (p.vehicles.size() > 1) throw std::invalid_argument("flight loop: one vehicle only");
  if (p.vehicles.empty()) p.vehicles.push_back("/uav1");
  return p;
}

}  // namespace

FlightLoop::FlightLoop(FlightSpec spec)
    : spec_(std::move(spec)),
      path_(path::path_from_msg(spec_.path)),
      sim_(one_vehicle(spec_.sim)),
      estimator_(spec_.ekf),
      controller_(spec_.controller, spec_.policy)
{
  sim_.set_path(0, spec_.path.path_id(), spec_.path.v_d(), path_);
  const std::string why = controller_.set_path(spec_.path);
  if (!why.empty()) throw std::invalid_argument("flight loop: " + why);
}

std::string FlightLoop::submit(const sim::SimCommandData& command) { return sim_.submit(command, 0); }

bool FlightLoop::step(FlightStep* out)
{
  const sim::SimParams& p = sim_.params();
  if (p.max_steps > 0 && sim_.step_index() >= p.max_steps) return false;
  if (p.duration > 0 && sim_.time_ns() >= std::llround(p.duration * 1e9)) return false;

  const std::vector<sim::VehicleOutputs> outputs = sim_.begin_step();
  const sim::VehicleOutputs& o = outputs.at(0);
  const std::int64_t t_ns = sim_.time_ns();
  FlightStep result;
  result.t_ns = t_ns;
  std::optional<controller::StepOutput> recomputed;
  if (o.episode_start) {
    const msg::EpisodeStart episode = sim::episode_msg(*o.episode_start);
    estimator_.on_episode_start(static_cast<double>(o.episode_start->stamp_ns) * 1e-9);
    if (controller_.on_episode(episode)) recomputed = controller_.recompute();
  }
  result.running = o.running;
  if (!o.running) {
    if (out) *out = result;
    sim_.end_step();
    return true;
  }
  result.truth = sim::truth_msg(o.truth, t_ns, o.step, o.episode);
  if (spec_.perfect_state) {
    result.state = sim::perfect_state_msg(o.truth, t_ns);
  } else {
    // Through the messages, as over DDS: stamps in integer nanoseconds.
    for (const auto& s : o.gnss) estimator_.on_gnss(estimator::from_msg(sim::gnss_msg(s)));
    for (const auto& s : o.imu) estimator_.on_imu(estimator::from_msg(sim::imu_msg(s)));
    for (const auto& s : o.airspeed) estimator_.on_airspeed(estimator::from_msg(sim::airspeed_msg(s)));
    result.state = estimation::to_msg(estimator_.state_at(t_ns));
  }
  result.output = controller_.on_state(estimation::from_msg(result.state));  // as the node converts it
  if (!result.output) result.output = recomputed;
  if (result.output) {
    const msg::ControlCommand& c = result.output->command;
    if (c.episode() == o.episode) sim_.set_command(0, c.u_v(), c.u_w());
  }
  sim_.end_step();
  if (out) *out = std::move(result);
  return true;
}

void FlightLoop::run(const std::function<void(const FlightStep&)>& on_step)
{
  FlightStep s;
  while (step(&s))
    if (on_step) on_step(s);
}

}  // namespace curvetrack::offline
