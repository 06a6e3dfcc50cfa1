#include "sim/run_summary.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace curvetrack::sim {

std::string summary_lines(const Simulator& sim, const RunFigures& figures)
{
  std::ostringstream s;
  auto metres = [](double v) {
    if (std::isnan(v)) return std::string("n/a");
    std::ostringstream m;
    m << std::fixed << std::setprecision(2) << v << " m";
    return m.str();
  };
  for (std::size_t i = 0; i < figures.vehicles.size(); ++i) {
    const VehicleCounters& c = sim.counters(i);
    const GroundState& g = sim.ground(i);
    const VehicleRunFigures& f = figures.vehicles[i];
    s << "curvetrack-sim: summary: " << sim.vehicle_name(i) << ": " << c.steps << " steps (" << std::fixed
      << std::setprecision(1) << static_cast<double>(sim.time_ns()) * 1e-9 << " s)" << std::defaultfloat
      << ", y_e RMSE ";
    if (f.tracking_samples == 0)
      s << "n/a (no control/tracking received)";
    else
      s << metres(f.y_e_rmse) << " (" << metres(f.y_e_rmse_late) << " after 20 s)";
    s << ", min z " << metres(g.min_z) << ", " << c.clipped_commands << " commands outside the box";
    if (c.unflyable_commands > 0) s << ", " << c.unflyable_commands << " outside what the airframe holds";
    if (g.crashed)
      s << ", CRASHED at t = " << std::fixed << std::setprecision(2) << g.crash_time << " s" << std::defaultfloat;
    else if (c.crashes > 0)
      s << ", crashed " << c.crashes << " times (reset since)";
    else
      s << ", not crashed";
    s << "\n";
  }
  return s.str();
}

std::string run_summary(const SimParams& params, const Simulator& sim, const RunFigures& figures)
{
  std::ostringstream s;
  const double sim_time = static_cast<double>(sim.time_ns()) * 1e-9;
  s << "# curvetrack-sim run summary\n";
  s << "mode: " << to_string(params.mode) << "\n";
  s << "model: " << to_string(params.model) << "\n";
  s << "seed: " << params.seed << "\n";
  s << "steps: " << sim.step_index() << "\n";
  s << "sim_time: " << sim_time << "\n";
  s << "wall_time: " << figures.wall_seconds << "\n";
  s << "steps_per_second: "
    << (figures.wall_seconds > 0 ? static_cast<double>(sim.step_index()) / figures.wall_seconds : 0.0) << "\n";
  s << "rejected_paths: " << figures.rejected_paths << "\n";
  s << "throttled_steps: " << figures.throttled_steps
    << "  # steps whose outputs waited for a reader's acknowledgments\n";
  s << "unpublished_samples: " << figures.unpublished_samples << "\n";
  s << "clock_published: " << figures.clock_published << "\n";
  if (figures.realtime_loop) {
    const RealtimeLoopFigures& r = *figures.realtime_loop;
    s << "realtime_loop:  # a step's outputs written -> the first command answering it arrives here [ms], from t = "
      << params.realtime_loop_from << " s\n";
    s << "  latency_ms: {samples: " << r.samples << ", p50: " << r.p50_ms << ", p99: " << r.p99_ms
      << ", max: " << r.max_ms << "}\n";
    s << "  missed_periods: " << r.missed_periods << "  # steps flown with an older command of the episode\n";
  }
  s << "vehicles:\n";
  for (std::size_t i = 0; i < figures.vehicles.size(); ++i) {
    const VehicleCounters& c = sim.counters(i);
    const VehicleRunFigures& f = figures.vehicles[i];
    s << "  \"" << sim.vehicle_name(i) << "\":\n";
    s << "    steps: " << c.steps << "\n";
    s << "    resets: " << c.resets << "\n";
    s << "    episode: " << sim.episode(i) << "\n";
    s << "    clipped_commands: " << c.clipped_commands << "\n";
    s << "    non_finite_commands: " << c.non_finite_commands << "\n";
    s << "    lockstep_timeouts: " << f.lockstep_timeouts << "\n";
    s << "    ignored_commands: " << f.ignored_commands << "\n";
    if (figures.realtime_loop) s << "    missed_periods: " << f.missed_periods << "\n";
    s << "    rejected_sim_commands: " << c.rejected_sim_commands << "\n";
    s << "    unflyable_commands: " << c.unflyable_commands << "\n";
    const GroundState& g = sim.ground(i);
    s << "    crashes: " << c.crashes << "\n";
    s << "    crashed: " << (g.crashed ? "true" : "false") << "\n";
    if (c.crashes > 0)
      s << "    crash: {t: " << g.crash_time << ", x: " << g.crash_x << ", y: " << g.crash_y << ", z: " << g.crash_z
        << "}\n";
    s << "    min_z: " << g.min_z << "\n";
    s << "    altitude_command: " << sim.altitude_command() << "\n";
    // Samples written per topic (a recording of the run must hold as many).
    s << "    published: {";
    for (std::size_t k = 0; k < f.published.size(); ++k)
      s << (k == 0 ? "" : ", ") << f.published[k].first << ": " << f.published[k].second;
    s << "}\n";
    s << "    tracking: {samples: " << f.tracking_samples << ", y_e_rmse: " << f.y_e_rmse
      << ", y_e_rmse_after_20s: " << f.y_e_rmse_late << "}\n";
    // The final truth to the last bit: two lockstep runs with the same inputs must agree here.
    const aircraft::TruthState t = sim.truth(i);
    s << std::setprecision(17) << "    final: {x: " << t.x << ", y: " << t.y << ", psi: " << t.psi
      << ", airspeed: " << t.airspeed << "}\n"
      << std::setprecision(6);
  }
  s << "rejections:" << (sim.rejections().empty() ? " {}\n" : "\n");
  for (const auto& [why, n] : sim.rejections()) s << "  \"" << why << "\": " << n << "\n";
  return s.str();
}

}  // namespace curvetrack::sim
