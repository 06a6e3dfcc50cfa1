#include "metrics/run_metrics.hpp"

#include <algorithm>

#include <cmath>
#include <stdexcept>
#include <string>

#include "metrics/signal_metrics.hpp"

namespace curvetrack::metrics {

void MetricsParams::validate() const
{
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("metrics: ") + what);
  };
  need(std::isfinite(convergence_window) && convergence_window >= 0.0, "convergence_window must be >= 0 s");
  need(std::isfinite(converge_band) && converge_band > 0.0, "converge_band must be > 0 m");
  need(std::isfinite(converge_hold) && converge_hold >= 0.0, "converge_hold must be >= 0 s");
  need(std::isfinite(corner_half_width) && corner_half_width >= 0.0, "corner_half_width must be >= 0 m");
  curvature.validate();
}

std::size_t count_outside_box(const std::vector<CommandSample>& commands, const InputBox& box)
{
  std::size_t n = 0;
  for (const auto& c : commands)
    if (!(c.u_v >= box.v_min && c.u_v <= box.v_max && c.u_w >= -box.w_max && c.u_w <= box.w_max)) ++n;
  return n;
}

RunMetrics compute_run_metrics(const RunData& run, const MetricsParams& params)
{
  params.validate();
  if (run.tracking.empty()) throw std::invalid_argument("metrics: the run has no tracking samples");

  const std::size_t n = run.tracking.size();
  std::vector<double> t(n), x(n), y(n), psi(n), cost(n), ev(n), ew(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& k = run.tracking[i];
    t[i] = k.t;
    x[i] = k.x_e;
    y[i] = k.y_e;
    psi[i] = k.psi_e;
    cost[i] = k.cost_rate;
    ev[i] = k.u_tilde_v * k.u_tilde_v;
    ew[i] = k.u_tilde_w * k.u_tilde_w;
  }
  const double t0 = t.front();
  const double steady = t0 + params.convergence_window;

  RunMetrics m;
  m.tracking_samples = n;
  m.duration = t.back() - t0;
  m.cross_track_rmse = rms(t, y, steady);
  m.cross_track_rmse_all = rms(t, y);
  m.heading_rmse = rms(t, psi, steady);
  m.heading_rmse_all = rms(t, psi);
  m.along_track_rmse = rms(t, x, steady);
  m.along_track_rmse_all = rms(t, x);
  m.cost = integral(t, cost);
  m.control_effort_v = integral(t, ev);
  m.control_effort_w = integral(t, ew);
  m.control_effort = m.control_effort_v + m.control_effort_w;
  const double tc = convergence_time(t, y, params.converge_band, params.converge_hold);
  m.convergence_time = std::isnan(tc) ? tc : tc - t0;

  if (!run.path.s.empty()) {
    const auto points = curvature_change_points(run.path, params.curvature);
    m.curvature_change_points = points.size();
    double worst = -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (t[i] < steady) continue;
      if (!near_any(run.tracking[i].s, points, params.corner_half_width, run.path.length, run.path.closed)) continue;
      worst = std::max(worst, std::abs(y[i]));
    }
    if (worst >= 0.0) m.max_cross_track_near_curvature_changes = worst;
  }

  m.commands = run.commands.size();
  m.commands_outside_box = count_outside_box(run.commands, run.box);
  m.sim_clipped_commands = run.sim_clipped_commands;
  if (!run.altitude.empty()) {
    std::vector<double> ta, dz;
    m.min_altitude = run.altitude.front().z;
    for (const auto& a : run.altitude) {
      m.min_altitude = std::min(m.min_altitude, a.z);
      ta.push_back(a.t);
      dz.push_back(a.z - a.z_command);
    }
    m.altitude_rmse = rms(ta, dz);
  }
  m.crash_time = run.crash_time;
  return m;
}

}  // namespace curvetrack::metrics
