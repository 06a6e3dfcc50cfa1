#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aircraft/fixed_wing_vehicle.hpp"
#include "aircraft/wind.hpp"

using namespace curvetrack::aircraft;

namespace {

struct ChannelStats {
  double variance = 0;
  double autocorrelation_at_lag = 0;  // normalised
};

ChannelStats stats(const std::vector<double>& x, std::size_t lag)
{
  double mean = 0;
  for (double v : x) mean += v / x.size();
  double var = 0, cov = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    var += (x[i] - mean) * (x[i] - mean);
    if (i + lag < x.size()) cov += (x[i] - mean) * (x[i + lag] - mean);
  }
  var /= x.size();
  cov /= (x.size() - lag);
  return {var, cov / var};
}

}  // namespace

// Long run (20000 s at 20 Hz): variance within 20% of sigma^2 and the correlation at a lag of
// one scale length L/V plausible: exp(-1) for the first-order u filter, exp(-1)/2 for the
// second-order v, w filters (Dryden: R(xi) = sigma^2 exp(-xi/L) (1 - xi/(2L))).
TEST(Dryden, GustVarianceAndCorrelationLengthMatchTheModel)
{
  for (const DrydenParams& p : {DrydenParams::low_altitude_light(), DrydenParams::low_altitude_moderate()}) {
    const double h = 0.05;
    DrydenGust gust(p, h, 42);
    const std::size_t n = 400000;
    std::vector<double> u(n), v(n), w(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d g = gust.step();
      u[i] = g(0);
      v[i] = g(1);
      w[i] = g(2);
    }
    const auto lag = [&](double L) { return static_cast<std::size_t>(std::lround(L / p.airspeed / h)); };
    const ChannelStats su = stats(u, lag(p.L_u)), sv = stats(v, lag(p.L_v)), sw = stats(w, lag(p.L_w));
    EXPECT_NEAR(su.variance / (p.sigma_u * p.sigma_u), 1.0, 0.2);
    EXPECT_NEAR(sv.variance / (p.sigma_v * p.sigma_v), 1.0, 0.2);
    EXPECT_NEAR(sw.variance / (p.sigma_w * p.sigma_w), 1.0, 0.2);
    EXPECT_NEAR(su.autocorrelation_at_lag, std::exp(-1.0), 0.1);
    EXPECT_NEAR(sv.autocorrelation_at_lag, 0.5 * std::exp(-1.0), 0.1);
    EXPECT_NEAR(sw.autocorrelation_at_lag, 0.5 * std::exp(-1.0), 0.1);
  }
}

TEST(Dryden, SameSeedSameGusts)
{
  DrydenGust a(DrydenParams::low_altitude_light(), 0.01, 7), b(DrydenParams::low_altitude_light(), 0.01, 7),
      c(DrydenParams::low_altitude_light(), 0.01, 8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d ga = a.step(), gb = b.step(), gc = c.step();
    EXPECT_EQ(ga, gb);
    differs = differs || (ga - gc).norm() > 1e-9;
  }
  EXPECT_TRUE(differs);
}

TEST(Dryden, NoTurbulenceIsCalm)
{
  DrydenGust g(DrydenParams::none(), 0.01, 1);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(g.step().norm(), 0.0);
}

TEST(Dryden, BadParametersThrow)
{
  DrydenParams p = DrydenParams::low_altitude_light();
  p.L_u = 0;
  EXPECT_THROW(DrydenGust(p, 0.01, 1), std::invalid_argument);
  EXPECT_THROW(DrydenGust(DrydenParams::low_altitude_light(), -1.0, 1), std::invalid_argument);
}

TEST(Discretize, MatchesScalarClosedForm)
{
  Eigen::MatrixXd A(1, 1), B(1, 1), Ad, Qd;
  A << -0.5;
  B << 2.0;
  discretize_lti(A, B, 0.1, Ad, Qd);
  EXPECT_NEAR(Ad(0, 0), std::exp(-0.05), 1e-12);
  EXPECT_NEAR(Qd(0, 0), 4.0 * (1 - std::exp(-0.1)) / 1.0, 1e-10);
}

// Steady wind: ground velocity = air velocity + wind; truth reports the wind in ENU.
TEST(Wind, SteadyWindAddsToGroundVelocity)
{
  FixedWingConfig c;
  c.steady_wind_enu = Eigen::Vector3d(3.0, -2.0, 0.0);
  FixedWingVehicle v(c);
  v.reset(ResetState{{0, 0, M_PI / 2}, 100, 19.0});  // heading north
  for (int i = 0; i < 1000; ++i) v.step(19.0, 0.0, 0.01);
  const TruthState t = v.truth();
  EXPECT_NEAR(t.wind_x, 3.0, 1e-9);
  EXPECT_NEAR(t.wind_y, -2.0, 1e-9);
  EXPECT_NEAR(t.airspeed, 19.0, 0.1);
  EXPECT_NEAR(t.vx, 3.0 + 19.0 * std::cos(t.psi), 0.3);
  EXPECT_NEAR(t.vy, -2.0 + 19.0 * std::sin(t.psi), 0.3);
  EXPECT_NEAR(t.z, 100.0, 0.5);
}

TEST(Wind, ModerateTurbulenceIsFlownAndSeeded)
{
  FixedWingConfig c;
  c.turbulence = DrydenParams::low_altitude_moderate();
  c.seed = 5;
  FixedWingVehicle a(c), b(c);
  double max_wind = 0;
  for (int i = 0; i < 2000; ++i) {
    a.step(19.0, 0.1, 0.01);
    b.step(19.0, 0.1, 0.01);
    max_wind = std::max(max_wind, std::hypot(a.truth().wind_x, a.truth().wind_y));
  }
  EXPECT_EQ(a.truth().x, b.truth().x);  // deterministic
  EXPECT_GT(max_wind, 0.5);
  EXPECT_NEAR(a.truth().z, 100.0, 10.0);  // gusty but held
  EXPECT_NEAR(a.truth().airspeed, 19.0, 5.0);
}

TEST(Dryden, PresetsByName)
{
  EXPECT_EQ(DrydenParams::preset("low_altitude_moderate").sigma_u, 2.12);
  EXPECT_EQ(DrydenParams::preset("none").sigma_w, 0.0);
  EXPECT_EQ(DrydenParams::preset("medium_altitude_light").L_w, 533.0);
  EXPECT_THROW(DrydenParams::preset("severe"), std::invalid_argument);
}
