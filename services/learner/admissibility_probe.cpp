#include "learner/admissibility_probe.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "time/time_point.hpp"

namespace curvetrack::learner {

void ProbeSettings::validate() const
{
  auto require = [](bool ok, const char* field, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("probe.") + field + ": " + what);
  };
  require(episodes >= 0, "episodes", "must be >= 0");
  require(std::isfinite(duration) && duration > 0.0, "duration", "must be > 0");
  require(std::isfinite(y_tolerance) && y_tolerance > 0.0, "y_tolerance", "must be > 0");
  require(std::isfinite(hold) && hold > 0.0 && hold < duration, "hold", "must be > 0 and shorter than probe.duration");
  require(std::isfinite(cut_radius) && cut_radius > 0.0, "cut_radius", "must be > 0");
}

std::string ProbeResult::describe() const
{
  std::ostringstream s;
  s << "converged from " << converged << " of " << probed << " starts (" << std::lround(100.0 * fraction_converged()) << " %), "
    << bounded << " of " << probed << " bounded";
  return s.str();
}

AdmissibilityProbe::AdmissibilityProbe(ProbeSettings settings) : settings_(settings) { settings_.validate(); }

void AdmissibilityProbe::add(const std::string& vehicle, const FlightSample& m)
{
  Track& t = tracks_[{vehicle, m.episode}];
  if (t.finished) return;
  const double end = m.end_seconds();
  const double start = m.start_seconds();
  if (!std::isfinite(end) || !std::isfinite(start)) return;
  if (t.samples == 0 || start < t.first_start) t.first_start = start;
  t.last_end = std::max(t.last_end, end);
  for (const auto& [e, at] : {std::make_pair(&m.irl.e_start, start), std::make_pair(&m.irl.e_end, end)}) {
    const double x = (*e)[0], y = (*e)[1];
    if (!std::isfinite(x) || !std::isfinite(y)) {
      t.max_abs = INFINITY;  // a non-finite error is as bad as leaving the compact set
      continue;
    }
    t.max_abs = std::max({t.max_abs, std::abs(x), std::abs(y)});
    if (std::abs(y) >= settings_.y_tolerance) t.last_off = std::max(t.last_off, at);
  }
  ++t.samples;
}

void AdmissibilityProbe::finish(const std::string& vehicle, std::uint32_t episode, bool cut)
{
  auto it = tracks_.find({vehicle, episode});
  if (it == tracks_.end() || it->second.finished || it->second.samples == 0 || done()) return;
  Track& t = it->second;
  t.finished = true;
  const bool bounded = !cut && t.max_abs <= settings_.cut_radius;
  const bool long_enough = t.last_end - t.first_start >= settings_.hold;
  const bool converged = bounded && long_enough && t.last_off <= t.last_end - settings_.hold;
  ++result_.probed;
  if (bounded) ++result_.bounded;
  if (converged) ++result_.converged;
}

}  // namespace curvetrack::learner
