#include "offline/flight_metrics.hpp"

#include <cmath>
#include <limits>
#include <ostream>

#include "metrics/run_metrics.hpp"
#include "metrics/signal_metrics.hpp"
#include "time/time_point.hpp"

namespace curvetrack::offline {

FlightRecorder::FlightRecorder(const path::Path& path, InputBox box, double window)
    : path_(path), box_(box), window_(window)
{}

void FlightRecorder::add(const FlightStep& s)
{
  if (!s.running) return;
  min_z_ = std::min(min_z_, s.truth.z());
  if (!s.output || !s.output->has_tracking) return;
  const double t = time::to_seconds(s.t_ns);
  if (!started_) {
    t0_ = t;
    started_ = true;
  }
  s_hint_ =
      has_hint_ ? path_.nearest(s.truth.x(), s.truth.y(), s_hint_, 200.0) : path_.nearest(s.truth.x(), s.truth.y());
  has_hint_ = true;
  const path::PathPoint near = path_.at(s_hint_);
  const auto& k = s.output->tracking;
  const auto& c = s.output->command;
  rows_.push_back({t - t0_, s.truth.x(), s.truth.y(), s.truth.z(), s.truth.psi(), k.x_e(), k.y_e(), k.psi_e(), c.u_v(),
                   c.u_w(), k.cost_rate(), std::hypot(near.x - s.truth.x(), near.y - s.truth.y())});
}

FlightMetrics FlightRecorder::metrics() const
{
  FlightMetrics m;
  m.min_z = min_z_;
  if (rows_.empty()) return m;
  metrics::RunData run;
  run.box = box_;
  std::vector<double> t, d;
  for (const Row& r : rows_) {
    metrics::TrackingSample k;
    k.t = r.t;
    k.x_e = r.x_e;
    k.y_e = r.y_e;
    k.psi_e = r.psi_e;
    k.cost_rate = r.cost_rate;
    run.tracking.push_back(k);
    run.commands.push_back({r.t, r.u_v, r.u_w});
    t.push_back(r.t);
    d.push_back(r.path_distance);
  }
  metrics::MetricsParams params;
  params.convergence_window = window_;
  const metrics::RunMetrics rm = metrics::compute_run_metrics(run, params);
  m.y_e_rmse_20 = rm.cross_track_rmse;
  m.psi_e_rmse_20 = rm.heading_rmse;
  m.x_e_rmse_20 = rm.along_track_rmse;
  m.cost_J = rm.cost;
  m.commands = rm.commands;
  m.commands_outside_box = rm.commands_outside_box;
  m.converge_time = rm.convergence_time;
  m.path_distance_rmse_20 = metrics::rms(t, d, window_);
  std::vector<double> y;
  for (const Row& r : rows_) y.push_back(r.y_e);
  m.max_abs_y_e_20 = metrics::max_abs(t, y, window_);
  std::size_t n = 0, saturated = 0;
  double variation = 0.0, t_first = 0.0, t_last = 0.0;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (rows_[i].t < window_) continue;
    if (n == 0) t_first = rows_[i].t;
    t_last = rows_[i].t;
    ++n;
    if (std::abs(rows_[i].u_w) >= 0.98 * box_.w_max) ++saturated;
    if (i > 0 && rows_[i - 1].t >= window_) variation += std::abs(rows_[i].u_w - rows_[i - 1].u_w);
  }
  m.u_w_saturated_fraction_20 = n ? static_cast<double>(saturated) / static_cast<double>(n) : metrics::kNotAvailable;
  m.u_w_total_variation_per_s = t_last > t_first ? variation / (t_last - t_first) : metrics::kNotAvailable;
  return m;
}

void FlightRecorder::write_csv(std::ostream& out) const
{
  out << "t,x,y,z,psi,x_e,y_e,psi_e,u_v,u_w,cost_rate,path_distance\n";
  for (const Row& r : rows_)
    out << r.t << ',' << r.x << ',' << r.y << ',' << r.z << ',' << r.psi << ',' << r.x_e << ',' << r.y_e << ','
        << r.psi_e << ',' << r.u_v << ',' << r.u_w << ',' << r.cost_rate << ',' << r.path_distance << '\n';
}

}  // namespace curvetrack::offline
