// Metrics of sampled signals e(t): time-weighted RMS, integrals, convergence time. The building
// blocks of the run metrics of docs/algorithm.md section 9 (run_metrics.hpp).
//
// Samples need not be evenly spaced (DDS "sensor" topics may drop a few): every metric weighs a
// sample by the time it covers (trapezoid rule), so a gap neither inflates nor hides an error.
// Every function takes t (non-decreasing) and a signal of the same size, and throws
// std::invalid_argument otherwise; "not available" is NaN (e.g. no sample in the window).
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

namespace curvetrack::metrics {

constexpr double kNotAvailable = std::numeric_limits<double>::quiet_NaN();

// Trapezoid integral of f over the whole record (0 for fewer than two samples).
double integral(const std::vector<double>& t, const std::vector<double>& f);

// Time-weighted RMS of e over the samples with t >= t_from:
//   sqrt( integral e^2 dt / (t_last - t_first) )   (trapezoid on e^2),
// |e| of the only sample when one falls in the window, NaN when none does.
double rms(const std::vector<double>& t, const std::vector<double>& e,
           double t_from = -std::numeric_limits<double>::infinity());

// rms() one sample at a time, for a service that cannot keep the record (a long run): the same
// trapezoid on e^2, over the samples added with t >= t_from (the first one added fixes nothing).
// A sample not later than the previous one is ignored (a repeated or late sample).
class RunningRms {
 public:
  explicit RunningRms(double t_from = -std::numeric_limits<double>::infinity()) : t_from_(t_from) {}
  void add(double t, double e);
  double value() const;  // NaN before the first sample in the window
  std::size_t samples() const { return n_; }

 private:
  double t_from_;
  std::size_t n_ = 0;
  double t_first_ = 0.0, t_last_ = 0.0, e_last_ = 0.0, sum_ = 0.0, sum_sq_ = 0.0;
};

// Largest |e| over the samples with t >= t_from (NaN when none).
double max_abs(const std::vector<double>& t, const std::vector<double>& e,
               double t_from = -std::numeric_limits<double>::infinity());

// The first time t_c at which |e| enters the band |e| < band and stays in it for at least `hold`
// seconds: t_c is a sample time, every sample in [t_c, t_c + hold] has |e| < band and the record
// reaches t_c + hold. NaN when that never happens (also when the record ends before the hold is
// complete). Throws std::invalid_argument for band <= 0 or hold < 0.
double convergence_time(const std::vector<double>& t, const std::vector<double>& e, double band, double hold);

}  // namespace curvetrack::metrics
