#include "metrics/curvature_events.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace curvetrack::metrics {

void PathProfile::validate() const
{
  if (s.size() != kappa.size())
    throw std::invalid_argument("path profile: " + std::to_string(s.size()) + " arc lengths but " +
                                std::to_string(kappa.size()) + " curvatures");
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i]) || !std::isfinite(kappa[i]))
      throw std::invalid_argument("path profile: non-finite value at sample " + std::to_string(i));
    if (i > 0 && !(s[i] > s[i - 1]))
      throw std::invalid_argument("path profile: arc length must increase (sample " + std::to_string(i) + ")");
  }
  if (!std::isfinite(length) || (!s.empty() && length < s.back()))
    throw std::invalid_argument("path profile: length must be finite and >= the last sample's arc length");
}

void CurvatureEventParams::validate() const
{
  if (!(rate_fraction > 0.0 && rate_fraction <= 1.0))
    throw std::invalid_argument("curvature events: rate_fraction must be in (0, 1]");
  if (!(sign_epsilon_fraction >= 0.0 && sign_epsilon_fraction < 1.0))
    throw std::invalid_argument("curvature events: sign_epsilon_fraction must be in [0, 1)");
}

double arc_distance(double a, double b, double length, bool closed)
{
  if (!closed || !(length > 0.0)) return std::abs(a - b);
  double d = std::fmod(std::abs(a - b), length);
  return std::min(d, length - d);
}

bool near_any(double s, const std::vector<double>& points, double half_width, double length, bool closed)
{
  for (double p : points)
    if (arc_distance(s, p, length, closed) <= half_width) return true;
  return false;
}

std::vector<double> curvature_change_points(const PathProfile& path, const CurvatureEventParams& params)
{
  path.validate();
  params.validate();
  // A closed path's samples may repeat the start at s = length: drop that copy.
  std::vector<double> s = path.s, k = path.kappa;
  if (path.closed && s.size() > 2 && std::abs(s.back() - path.length) < 1e-9 * std::max(1.0, path.length) &&
      std::abs(s.front()) < 1e-9 * std::max(1.0, path.length)) {
    s.pop_back();
    k.pop_back();
  }
  const std::size_t n = s.size();
  if (n < 3) return {};
  const bool wrap = path.closed && path.length > s.back();

  // Central differences of kappa (one-sided at the ends of an open path).
  std::vector<double> rate(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t prev = i == 0 ? (wrap ? n - 1 : 0) : i - 1;
    std::size_t next = i + 1 == n ? (wrap ? 0 : n - 1) : i + 1;
    double ds = 0.0;
    if (next != prev) {
      ds = s[next] - s[prev];
      if (wrap && ds <= 0.0) ds += path.length;
    }
    rate[i] = ds > 0.0 ? (k[next] - k[prev]) / ds : 0.0;
  }

  std::vector<double> points;
  double max_kappa = 0.0, max_rate = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    max_kappa = std::max(max_kappa, std::abs(k[i]));
    max_rate = std::max(max_rate, std::abs(rate[i]));
  }

  // Sign changes, between consecutive samples that are not "straight".
  const double eps = params.sign_epsilon_fraction * max_kappa;
  if (max_kappa > 0.0) {
    std::vector<std::size_t> curved;
    for (std::size_t i = 0; i < n; ++i)
      if (std::abs(k[i]) > eps) curved.push_back(i);
    const std::size_t m = curved.size();
    for (std::size_t j = 0; j + 1 < m + (wrap && m > 1 ? 1 : 0); ++j) {
      const std::size_t a = curved[j], b = curved[(j + 1) % m];
      if ((k[a] > 0.0) == (k[b] > 0.0)) continue;
      double sb = s[b];
      if (sb <= s[a]) sb += path.length;  // across the wrap
      double z = s[a] + (sb - s[a]) * k[a] / (k[a] - k[b]);
      if (wrap && z >= path.length) z -= path.length;
      points.push_back(z);
    }
  }

  // Peaks of |dkappa/ds| within each stretch above the threshold.
  if (max_rate > 0.0) {
    const double threshold = params.rate_fraction * max_rate;
    auto above = [&](std::size_t i) { return std::abs(rate[i]) >= threshold; };
    // On a closed path, start scanning below the threshold so a stretch that wraps stays whole.
    std::size_t start = 0;
    if (wrap) {
      while (start < n && above(start)) ++start;
      if (start == n) start = 0;
    }
    // The peak of a stretch; if |dkappa/ds| is flat at its top (a linear ramp of kappa, within
    // rounding), the middle of that plateau.
    auto peak_of = [&](const std::vector<std::size_t>& stretch) {
      double top = 0.0;
      for (std::size_t i : stretch) top = std::max(top, std::abs(rate[i]));
      std::size_t first = stretch.size(), last = 0;
      for (std::size_t j = 0; j < stretch.size(); ++j)
        if (std::abs(rate[stretch[j]]) >= top * (1.0 - 1e-6)) {
          first = std::min(first, j);
          last = j;
        }
      double a = s[stretch[first]], b = s[stretch[last]];
      if (b < a) b += path.length;  // the plateau wraps
      double mid = 0.5 * (a + b);
      if (wrap && mid >= path.length) mid -= path.length;
      return mid;
    };
    std::vector<std::size_t> stretch;
    for (std::size_t step = 0; step <= n; ++step) {
      const bool end_of_scan = step == n;
      const std::size_t i = (start + step) % n;
      if (!end_of_scan && above(i)) {
        stretch.push_back(i);
        continue;
      }
      if (!stretch.empty()) points.push_back(peak_of(stretch));
      stretch.clear();
      if (end_of_scan) break;
    }
  }

  std::sort(points.begin(), points.end());
  // Merge points closer than the typical sample spacing (a sign change at a rate peak).
  const double spacing = (s.back() - s.front()) / static_cast<double>(n - 1);
  std::vector<double> merged;
  for (double p : points)
    if (merged.empty() || p - merged.back() > spacing) merged.push_back(p);
  if (wrap && merged.size() > 1 && merged.front() + path.length - merged.back() <= spacing) merged.pop_back();
  return merged;
}

}  // namespace curvetrack::metrics
