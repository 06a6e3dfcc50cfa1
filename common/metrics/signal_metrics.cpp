#include "metrics/signal_metrics.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace curvetrack::metrics {

namespace {

void check(const std::vector<double>& t, const std::vector<double>& e, const char* what)
{
  if (t.size() != e.size())
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(t.size()) + " times but " +
                                std::to_string(e.size()) + " values");
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] >= t[i - 1]))
      throw std::invalid_argument(std::string(what) + ": times must be non-decreasing (sample " + std::to_string(i) + ")");
}

std::size_t first_at_or_after(const std::vector<double>& t, double t_from)
{
  std::size_t i = 0;
  while (i < t.size() && t[i] < t_from) ++i;
  return i;
}

}  // namespace

double integral(const std::vector<double>& t, const std::vector<double>& f)
{
  check(t, f, "integral");
  double sum = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) sum += 0.5 * (f[i] + f[i - 1]) * (t[i] - t[i - 1]);
  return sum;
}

double rms(const std::vector<double>& t, const std::vector<double>& e, double t_from)
{
  check(t, e, "rms");
  const std::size_t begin = first_at_or_after(t, t_from);
  if (begin >= t.size()) return kNotAvailable;
  double sum = 0.0;
  for (std::size_t i = begin + 1; i < t.size(); ++i) sum += 0.5 * (e[i] * e[i] + e[i - 1] * e[i - 1]) * (t[i] - t[i - 1]);
  const double span = t.back() - t[begin];
  if (!(span > 0.0)) {  // one sample (or all at one time): the plain RMS of those samples
    double sq = 0.0;
    for (std::size_t i = begin; i < t.size(); ++i) sq += e[i] * e[i];
    return std::sqrt(sq / static_cast<double>(t.size() - begin));
  }
  return std::sqrt(sum / span);
}

void RunningRms::add(double t, double e)
{
  if (!(t >= t_from_) || (n_ > 0 && !(t > t_last_))) return;
  if (n_ > 0)
    sum_ += 0.5 * (e * e + e_last_ * e_last_) * (t - t_last_);
  else
    t_first_ = t;
  sum_sq_ += e * e;
  t_last_ = t;
  e_last_ = e;
  ++n_;
}

double RunningRms::value() const
{
  if (n_ == 0) return kNotAvailable;
  const double span = t_last_ - t_first_;
  if (!(span > 0.0)) return std::sqrt(sum_sq_ / static_cast<double>(n_));
  return std::sqrt(sum_ / span);
}

double max_abs(const std::vector<double>& t, const std::vector<double>& e, double t_from)
{
  check(t, e, "max_abs");
  const std::size_t begin = first_at_or_after(t, t_from);
  if (begin >= t.size()) return kNotAvailable;
  double m = 0.0;
  for (std::size_t i = begin; i < t.size(); ++i) {
    if (std::isnan(e[i])) return kNotAvailable;
    m = std::max(m, std::abs(e[i]));
  }
  return m;
}

double convergence_time(const std::vector<double>& t, const std::vector<double>& e, double band, double hold)
{
  check(t, e, "convergence_time");
  if (!(band > 0.0)) throw std::invalid_argument("convergence_time: band must be > 0");
  if (!(hold >= 0.0)) throw std::invalid_argument("convergence_time: hold must be >= 0");
  bool inside = false;
  double entered = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (std::abs(e[i]) < band) {  // NaN compares false: it breaks a stay in the band
      if (!inside) {
        inside = true;
        entered = t[i];
      }
      if (t[i] - entered >= hold) return entered;
    } else {
      inside = false;
    }
  }
  return kNotAvailable;
}

}  // namespace curvetrack::metrics
