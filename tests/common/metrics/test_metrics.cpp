// Metrics on synthetic signals whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "metrics/curvature_events.hpp"
#include "metrics/run_metrics.hpp"
#include "metrics/signal_metrics.hpp"

namespace curvetrack::metrics {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> times(double t_end, double dt)
{
  std::vector<double> t;
  for (int i = 0; i * dt <= t_end + 1e-9; ++i) t.push_back(i * dt);
  return t;
}

TEST(SignalMetrics, RmsOfAConstantIsItsMagnitude)
{
  const auto t = times(100.0, 0.1);
  EXPECT_NEAR(rms(t, std::vector<double>(t.size(), -3.0)), 3.0, 1e-12);
  EXPECT_NEAR(rms(t, std::vector<double>(t.size(), 3.0), 20.0), 3.0, 1e-12);
}

TEST(SignalMetrics, RmsOfASineOverWholePeriods)
{
  const auto t = times(10.0, 0.001);
  std::vector<double> e;
  for (double ti : t) e.push_back(2.0 * std::sin(2.0 * kPi * ti));
  EXPECT_NEAR(rms(t, e), 2.0 / std::sqrt(2.0), 1e-4);
}

TEST(SignalMetrics, RmsStartsAtTheWindow)
{
  const auto t = times(60.0, 0.5);
  std::vector<double> e;
  for (double ti : t) e.push_back(ti < 20.0 ? 10.0 : 1.0);
  EXPECT_NEAR(rms(t, e, 20.0), 1.0, 1e-12);
  EXPECT_GT(rms(t, e), 5.0);
  EXPECT_TRUE(std::isnan(rms(t, e, 61.0)));  // no sample in the window
}

TEST(SignalMetrics, RmsWeighsSamplesByTheTimeTheyCover)
{
  // e = 2 on [0, 1] (11 dense samples), then 0 until t = 9 (two samples): integral e^2 = 4 over 9 s.
  std::vector<double> t, e;
  for (int i = 0; i <= 10; ++i) {
    t.push_back(i * 0.1);
    e.push_back(2.0);
  }
  t.push_back(1.0);
  e.push_back(0.0);
  t.push_back(9.0);
  e.push_back(0.0);
  EXPECT_NEAR(rms(t, e), 2.0 / 3.0, 1e-12);
}

TEST(SignalMetrics, RunningRmsEqualsTheRecordsRms)
{
  // Uneven spacing, a window, a repeated and a late sample (ignored).
  std::vector<double> t, e;
  for (int i = 0; i < 400; ++i) {
    t.push_back(0.02 * i + (i % 7 == 0 ? 0.013 : 0.0));
    e.push_back(3.0 * std::sin(0.05 * i) + 0.5);
  }
  for (double from : {-1.0, 2.0, 7.5}) {
    RunningRms r(from);
    for (std::size_t i = 0; i < t.size(); ++i) {
      r.add(t[i], e[i]);
      if (i == 100) r.add(t[i], 1000.0);        // the same stamp again
      if (i == 200) r.add(t[i] - 1.0, 1000.0);  // a late one
    }
    EXPECT_NEAR(r.value(), rms(t, e, from), 1e-12) << from;
  }
  RunningRms empty(5.0);
  empty.add(1.0, 2.0);
  EXPECT_TRUE(std::isnan(empty.value()));
  RunningRms one;
  one.add(1.0, -2.0);
  EXPECT_DOUBLE_EQ(one.value(), 2.0);
}

TEST(SignalMetrics, IntegralOfAConstantRate)
{
  const auto t = times(40.0, 0.02);
  EXPECT_NEAR(integral(t, std::vector<double>(t.size(), 2.5)), 100.0, 1e-9);
  EXPECT_EQ(integral({1.0}, {5.0}), 0.0);
}

TEST(SignalMetrics, ConvergenceTimeOfAnExponential)
{
  // |y| = 12 exp(-t/3) < 2 from t* = 3 ln 6 on, and stays: the first sample after t*.
  const double dt = 0.01;
  const auto t = times(30.0, dt);
  std::vector<double> y;
  for (double ti : t) y.push_back(-12.0 * std::exp(-ti / 3.0));
  const double tc = convergence_time(t, y, 2.0, 5.0);
  EXPECT_GE(tc, 3.0 * std::log(6.0));
  EXPECT_LT(tc, 3.0 * std::log(6.0) + dt);
  // The record ends before the 5 s hold is complete: not converged.
  const std::vector<double> t_short(t.begin(), t.begin() + 900), y_short(y.begin(), y.begin() + 900);
  EXPECT_TRUE(std::isnan(convergence_time(t_short, y_short, 2.0, 5.0)));
}

TEST(SignalMetrics, ConvergenceNeedsTheWholeHold)
{
  const auto t = times(20.0, 0.1);
  std::vector<double> y;
  for (double ti : t) y.push_back((ti >= 2.0 && ti < 4.0) || ti >= 6.0 ? 0.5 : 5.0);  // in, out, in for good
  EXPECT_NEAR(convergence_time(t, y, 2.0, 5.0), 6.0, 1e-9);
  EXPECT_NEAR(convergence_time(t, y, 2.0, 1.0), 2.0, 1e-9);
  EXPECT_EQ(convergence_time(t, std::vector<double>(t.size(), 0.0), 2.0, 5.0), 0.0);
  EXPECT_THROW(convergence_time(t, y, 0.0, 5.0), std::invalid_argument);
}

TEST(SignalMetrics, RejectsMismatchedOrUnorderedInput)
{
  EXPECT_THROW(rms({0, 1}, {1}), std::invalid_argument);
  EXPECT_THROW(integral({0, 2, 1}, {1, 1, 1}), std::invalid_argument);
}

TEST(BoxViolations, CountsEveryCommandOutsideTheBox)
{
  InputBox box{10.0, 18.0, 0.6};
  const std::vector<CommandSample> commands = {
      {0.0, 14.0, 0.0},   // inside
      {0.1, 10.0, 0.6},   // on the boundary: inside
      {0.2, 18.0, -0.6},  // on the boundary: inside
      {0.3, 9.99, 0.0},   // below v_min
      {0.4, 18.5, 0.0},   // above v_max
      {0.5, 14.0, 0.61},  // |u_w| > w_max
      {0.6, 14.0, -0.7},
      {0.7, NAN, 0.0},    // not a valid command
  };
  EXPECT_EQ(count_outside_box(commands, box), 5u);
}

// kappa piecewise linear: straight, ramp up to 0.02 over [100, 110], constant, ramp down to -0.02
// over [200, 220] (zero at 210), constant, ramp to 0 over [300, 310], straight. Sampled every 1 m.
PathProfile bends_profile()
{
  PathProfile p;
  for (int i = 0; i <= 400; ++i) {
    const double s = i;
    double k = 0.0;
    if (s < 100) k = 0.0;
    else if (s < 110) k = 0.002 * (s - 100);
    else if (s < 200) k = 0.02;
    else if (s < 220) k = 0.02 - 0.002 * (s - 200);
    else if (s < 300) k = -0.02;
    else if (s < 310) k = -0.02 + 0.002 * (s - 300);
    p.s.push_back(s);
    p.kappa.push_back(k);
  }
  p.length = 400.0;
  return p;
}

TEST(CurvatureEvents, FindsBendEntriesExitsAndSignChanges)
{
  // |dkappa/ds| is flat along each ramp: the change point is the middle of the ramp.
  const auto points = curvature_change_points(bends_profile());
  ASSERT_EQ(points.size(), 3u) << ::testing::PrintToString(points);
  EXPECT_NEAR(points[0], 105.0, 1e-9);  // entering the left bend
  EXPECT_NEAR(points[1], 210.0, 1e-9);  // left to right: the sign change (the ramp's middle, merged)
  EXPECT_NEAR(points[2], 305.0, 1e-9);  // leaving the right bend
}

TEST(CurvatureEvents, ConstantCurvatureHasNone)
{
  PathProfile circle;
  for (int i = 0; i < 628; ++i) {
    circle.s.push_back(i);
    circle.kappa.push_back(0.01);
  }
  circle.length = 628.3;
  circle.closed = true;
  EXPECT_TRUE(curvature_change_points(circle).empty());
}

TEST(CurvatureEvents, ClosedPathWrapsAround)
{
  // kappa = 0.01 sin(2 pi s / L): sign changes at 0 (across the wrap) and L/2, where |dkappa/ds| peaks too.
  PathProfile p;
  const double L = 1000.0;
  for (int i = 0; i < 1000; ++i) {
    p.s.push_back(i);
    p.kappa.push_back(0.01 * std::sin(2.0 * kPi * i / L));
  }
  p.length = L;
  p.closed = true;
  const auto points = curvature_change_points(p);
  ASSERT_EQ(points.size(), 2u) << ::testing::PrintToString(points);
  EXPECT_NEAR(points[0], 0.0, 1.0);
  EXPECT_NEAR(points[1], 500.0, 1.0);
  EXPECT_NEAR(arc_distance(10.0, 990.0, L, true), 20.0, 1e-12);
  EXPECT_NEAR(arc_distance(10.0, 990.0, L, false), 980.0, 1e-12);
  EXPECT_TRUE(near_any(995.0, points, 10.0, L, true));
  EXPECT_FALSE(near_any(250.0, points, 10.0, L, true));
}

TEST(CurvatureEvents, RejectsABadProfile)
{
  PathProfile p = bends_profile();
  p.s[10] = p.s[9];
  EXPECT_THROW(curvature_change_points(p), std::invalid_argument);
  CurvatureEventParams bad;
  bad.rate_fraction = 0.0;
  EXPECT_THROW(curvature_change_points(bends_profile(), bad), std::invalid_argument);
}

TEST(RunMetrics, KnownAnswersOnASyntheticRun)
{
  // 60 s at 8 Hz (binary-exact times), VTP at 19 m/s. y_e = 1 except a 4 m bump passing the
  // curvature change at s = 599 (t in [30, 33], s in [570, 627]) and a 6 m bump far from it
  // (t in [50, 51], s in [950, 969]).
  RunData run;
  run.box = InputBox{10.0, 18.0, 0.6};
  const double dt = 0.125;
  for (int i = 0; i <= 480; ++i) {
    TrackingSample k;
    k.t = 100.0 + i * dt;  // t0 = 100: metrics are relative to the run start
    k.s = 19.0 * i * dt;
    k.y_e = (i >= 240 && i <= 264) ? 4.0 : (i >= 400 && i <= 408) ? 6.0 : 1.0;
    k.x_e = 0.5;
    k.psi_e = -0.1;
    k.u_tilde_v = 1.0;
    k.u_tilde_w = 0.5;
    k.cost_rate = 2.0;
    run.tracking.push_back(k);
    run.commands.push_back({k.t, i == 7 ? 20.0 : 15.0, 0.1});  // one command above v_max
  }
  // A path whose only curvature change is a step from left to right turning between s = 599 and 600.
  for (int i = 0; i <= 1200; ++i) {
    run.path.s.push_back(i);
    run.path.kappa.push_back(i < 600 ? 0.01 : -0.01);
  }
  run.path.length = 1200.0;
  run.sim_clipped_commands = 1;

  const auto m = compute_run_metrics(run);
  EXPECT_NEAR(m.duration, 60.0, 1e-12);
  EXPECT_EQ(m.tracking_samples, 481u);
  EXPECT_NEAR(m.along_track_rmse, 0.5, 1e-12);
  EXPECT_NEAR(m.along_track_rmse_all, 0.5, 1e-12);
  EXPECT_NEAR(m.heading_rmse, 0.1, 1e-12);
  EXPECT_NEAR(m.cost, 120.0, 1e-9);
  EXPECT_NEAR(m.control_effort_v, 60.0, 1e-9);
  EXPECT_NEAR(m.control_effort_w, 15.0, 1e-9);
  EXPECT_NEAR(m.control_effort, 75.0, 1e-9);
  EXPECT_EQ(m.curvature_change_points, 1u);  // the rate peak at 599 and the zero crossing at 599.5, merged
  EXPECT_NEAR(m.max_cross_track_near_curvature_changes, 4.0, 1e-12);
  EXPECT_EQ(m.commands, 481u);
  EXPECT_EQ(m.commands_outside_box, 1u);
  ASSERT_TRUE(m.sim_clipped_commands.has_value());
  EXPECT_EQ(*m.sim_clipped_commands, 1u);
  EXPECT_EQ(m.convergence_time, 0.0);  // |y_e| = 1 < 2 m from the start for more than 5 s
  // Cross-track RMSE over [20, 60] s, trapezoid: 284 segments at 1 m^2, the 4 m bump (24 inner
  // segments at 16, two edges at 8.5), the 6 m bump (8 inner at 36, two edges at 18.5).
  const double integral_y2 = dt * (284 * 1.0 + 24 * 16.0 + 2 * 8.5 + 8 * 36.0 + 2 * 18.5);
  EXPECT_NEAR(integral_y2, 126.25, 1e-12);
  EXPECT_NEAR(m.cross_track_rmse, std::sqrt(126.25 / 40.0), 1e-12);
  EXPECT_GT(m.cross_track_rmse_all, 1.0);
}

TEST(RunMetrics, ConvergenceIsRelativeToTheRunStart)
{
  RunData run;
  for (int i = 0; i <= 3000; ++i) {
    TrackingSample k;
    k.t = 50.0 + i * 0.01;
    k.y_e = 12.0 * std::exp(-(k.t - 50.0) / 3.0);
    run.tracking.push_back(k);
  }
  MetricsParams params;
  const auto m = compute_run_metrics(run, params);
  EXPECT_NEAR(m.convergence_time, 3.0 * std::log(6.0), 0.011);
  EXPECT_TRUE(std::isnan(m.max_cross_track_near_curvature_changes));  // no path given
  params.converge_band = -1.0;
  EXPECT_THROW(compute_run_metrics(run, params), std::invalid_argument);
  EXPECT_THROW(compute_run_metrics(RunData{}), std::invalid_argument);
}

}  // namespace
}  // namespace curvetrack::metrics
