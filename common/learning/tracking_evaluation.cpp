#include "learning/tracking_evaluation.hpp"

#include <cmath>
#include <stdexcept>

namespace curvetrack::learning {

void StartBox::validate() const
{
  if (!(x_e >= 0.0 && y_e >= 0.0 && psi_e >= 0.0) || !std::isfinite(x_e) || !std::isfinite(y_e) || !std::isfinite(psi_e))
    throw std::invalid_argument("start box: half-widths must be finite and >= 0");
  if (psi_e > 3.14159265358979323846 + 1e-9) throw std::invalid_argument("start box: psi_e half-width must be <= pi");
}

StartSampler::StartSampler(const path::Path& path, StartBox box, std::uint64_t seed) : path_(path), box_(box), rng_(seed) { box_.validate(); }

double StartSampler::uniform(double lo, double hi)
{
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // [0, 1)
  return lo + (hi - lo) * u;
}

TrackingStart StartSampler::next(double reserve)
{
  TrackingStart s;
  s.e0 = {uniform(-box_.x_e, box_.x_e), uniform(-box_.y_e, box_.y_e), uniform(-box_.psi_e, box_.psi_e)};
  const double span = path_.closed() ? path_.length() : std::max(0.0, path_.length() - reserve);
  s.s0 = uniform(0.0, span);
  return s;
}

void TrackingSettings::validate() const
{
  if (starts < 1) throw std::invalid_argument("evaluation: starts must be >= 1");
  box.validate();
  if (!(converge_within > 0.0) || !(hold >= 0.0) || !(y_tolerance > 0.0) || !(dt > 0.0) || !(v_d > 0.0))
    throw std::invalid_argument("evaluation: converge_within, dt, v_d, y_tolerance must be > 0 and hold >= 0");
}

std::vector<TrackingStart> random_starts(const path::Path& path, const TrackingSettings& settings)
{
  settings.validate();
  StartSampler sampler(path, settings.box, settings.seed);
  std::vector<TrackingStart> out;
  const double reserve = settings.v_d * (settings.converge_within + settings.hold);
  for (int i = 0; i < settings.starts; ++i) out.push_back(sampler.next(reserve));
  return out;
}

TrackingSummary evaluate_tracking(const EpisodeRunner& runner, control::Controller& controller, const std::vector<TrackingStart>& starts,
                                  const TrackingSettings& settings)
{
  settings.validate();
  TrackingSummary sum;
  double converge_time_sum = 0.0;
  for (const TrackingStart& start : starts) {
    EpisodeSettings es;
    es.dt = settings.dt;
    es.duration = settings.converge_within + settings.hold;
    es.v_d = settings.v_d;
    es.s0 = start.s0;
    es.e0 = start.e0;
    es.cost = settings.cost;
    es.cost_horizon = settings.converge_within;
    es.y_tolerance = settings.y_tolerance;
    const EpisodeResult r = runner.run(controller, es);
    StartOutcome o;
    o.start = start;
    o.cost = r.cost;
    o.outside_box = r.outside_box;
    o.converge_time = std::max(0.0, r.last_off_path + settings.dt);
    o.bounded = r.max_position_error <= settings.bounded_radius;
    if (o.bounded) ++sum.bounded;
    o.converged = !r.cut && r.last_off_path < settings.converge_within;
    if (o.converged) {
      ++sum.converged;
      converge_time_sum += o.converge_time;
    }
    sum.outside_box += o.outside_box;
    sum.mean_cost += o.cost;
    if (o.cost > sum.worst_cost || sum.outcomes.empty()) {
      sum.worst_cost = o.cost;
      sum.worst_index = sum.outcomes.size();
    }
    sum.outcomes.push_back(o);
  }
  const double n = static_cast<double>(starts.size());
  sum.fraction_converged = n > 0 ? sum.converged / n : 0.0;
  sum.mean_cost = n > 0 ? sum.mean_cost / n : 0.0;
  sum.fraction_bounded = n > 0 ? sum.bounded / n : 0.0;
  sum.mean_converge_time = sum.converged > 0 ? converge_time_sum / sum.converged : 0.0;
  return sum;
}

}  // namespace curvetrack::learning
