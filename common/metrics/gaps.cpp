#include "metrics/gaps.hpp"

#include <algorithm>
#include <cmath>

namespace curvetrack::metrics {

Gaps find_gaps(std::vector<double> t, const GapRule& rule)
{
  Gaps g;
  g.samples = t.size();
  std::sort(t.begin(), t.end());
  std::vector<double> dt;
  std::vector<double> starts;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] > t[i - 1]) {
      dt.push_back(t[i] - t[i - 1]);
      starts.push_back(t[i - 1]);
    }
  if (dt.empty()) return g;
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  g.step = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < dt.size(); ++i) {
    if (dt[i] > g.longest) {
      g.longest = dt[i];
      g.longest_start = starts[i];
    }
    if (is_gap(g, dt[i], rule)) {
      ++g.gaps;
      g.gap_time += dt[i];
      g.missing += static_cast<std::size_t>(std::llround(dt[i] / g.step)) - 1;
    }
  }
  return g;
}

bool is_gap(const Gaps& g, double dt, const GapRule& rule)
{
  return g.step > 0.0 && dt > rule.factor * g.step && dt > rule.min_gap;
}

}  // namespace curvetrack::metrics
