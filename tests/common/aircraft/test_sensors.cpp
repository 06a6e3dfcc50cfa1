#include <gtest/gtest.h>

#include <cmath>

#include "aircraft/sensors.hpp"
#include "core/angles.hpp"

using namespace curvetrack::aircraft;

namespace {
TruthState truth_at(double t)
{
  TruthState s;
  s.time = t;
  s.x = 19.0 * t;
  s.y = 5.0;
  s.z = 100;
  s.psi = 3.1;
  s.vx = 19.0;
  s.airspeed = 19.0;
  s.yaw_rate = 0.1;
  return s;
}
}  // namespace

TEST(Sensors, GnssRateLatencyAndStamps)
{
  GnssParams p;
  p.rate = 5.0;
  p.latency = 0.2;
  GnssSensor gnss(p, 3);
  std::vector<GnssSample> got;
  std::vector<double> release_times;
  for (int i = 0; i <= 1000; ++i) {  // 10 s at 100 Hz
    const double t = i * 0.01;
    gnss.observe(truth_at(t));
    for (const auto& s : gnss.take_released(t)) {
      got.push_back(s);
      release_times.push_back(t);
    }
  }
  ASSERT_GE(got.size(), 49u);
  ASSERT_LE(got.size(), 51u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(release_times[i] - got[i].stamp, 0.2, 1e-6);  // released exactly after the latency
    EXPECT_TRUE(got[i].fix);
    EXPECT_NEAR(got[i].x, 19.0 * got[i].stamp, 5.0);  // stamped at its true time
    if (i > 0) {
      EXPECT_NEAR(got[i].stamp - got[i - 1].stamp, 0.2, 1e-6);
    }
  }
}

TEST(Sensors, NoiseStatisticsMatchParameters)
{
  ImuParams p;
  p.heading = {0.02, 0.05, 0.0, 0.0};   // white 0.02, constant bias 0.05
  p.yaw_rate = {0.01, 0.0, 0.0, 0.0};
  p.latency = 0.0;
  ImuSensor imu(p, 11);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * 0.01;
    imu.observe(truth_at(t));
    for (const auto& s : imu.take_released(t)) {
      const double e = curvetrack::wrap_angle(s.heading - 3.1);
      sum += e;
      sum2 += e * e;
      ++n;
      EXPECT_GT(s.heading, -M_PI);  // wrapped into (-pi, pi]
      EXPECT_LE(s.heading, M_PI);
    }
  }
  const double mean = sum / n, std = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.05, 0.002);
  EXPECT_NEAR(std, 0.02, 0.002);
}

TEST(Sensors, RandomWalkBiasGrowsLikeSqrtTime)
{
  AirspeedParams p;
  p.airspeed = {0.0, 0.0, 0.0, 0.1};  // pure random walk, 0.1 m/s/sqrt(s)
  p.latency = 0.0;
  p.rate = 10.0;
  double sum2 = 0;
  const int runs = 200;
  for (int r = 0; r < runs; ++r) {
    AirspeedSensor a(p, 100 + r);
    double last = 0;
    for (int i = 0; i <= 1000; ++i) {  // 100 s
      a.observe(truth_at(i * 0.1));
      for (const auto& s : a.take_released(i * 0.1)) last = s.airspeed - 19.0;
    }
    sum2 += last * last;
  }
  EXPECT_NEAR(std::sqrt(sum2 / runs), 0.1 * std::sqrt(100.0), 0.25);
}

TEST(Sensors, SameSeedSameStreamAndDropoutReportsNoFix)
{
  GnssSensor a(GnssParams{}, 9), b(GnssParams{}, 9);
  b.set_available(false);
  int no_fix = 0;
  for (int i = 0; i < 300; ++i) {
    const double t = i * 0.01;
    a.observe(truth_at(t));
    b.observe(truth_at(t));
    const auto ra = a.take_released(t), rb = b.take_released(t);
    ASSERT_EQ(ra.size(), rb.size());
    for (const auto& s : rb) no_fix += !s.fix;
  }
  EXPECT_GT(no_fix, 10);
  // After the dropout ends the streams agree again (the noise kept running).
  b.set_available(true);
  GnssSensor c(GnssParams{}, 9);
  for (int i = 0; i < 300; ++i) c.observe(truth_at(i * 0.01));
  for (int i = 300; i < 400; ++i) {
    const double t = i * 0.01;
    a.observe(truth_at(t));
    b.observe(truth_at(t));
    const auto ra = a.take_released(t), rb = b.take_released(t);
    ASSERT_EQ(ra.size(), rb.size());
    for (std::size_t k = 0; k < ra.size(); ++k) EXPECT_EQ(ra[k].x, rb[k].x);
  }
}

TEST(Sensors, BadParametersThrow)
{
  GnssParams g;
  g.rate = 0;
  EXPECT_THROW(GnssSensor(g, 1), std::invalid_argument);
  ImuParams i;
  i.heading.white_std = -1;
  EXPECT_THROW(ImuSensor(i, 1), std::invalid_argument);
  AirspeedParams a;
  a.latency = NAN;
  EXPECT_THROW(AirspeedSensor(a, 1), std::invalid_argument);
}
