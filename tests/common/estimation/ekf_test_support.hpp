// Glue for the estimator tests: the sim's sensor samples -> the estimator's measurements, and a
// truth generator that follows the EKF's own process model (for consistency/NEES checks).
#pragma once

#include <cmath>
#include <random>

#include "aircraft/sensors.hpp"
#include "core/angles.hpp"
#include "estimation/tracking_ekf.hpp"

namespace curvetrack::estimation::testing {

inline GnssMeasurement to_measurement(const aircraft::GnssSample& s)
{
  return {s.stamp, s.fix, s.x, s.y, s.vx, s.vy, s.position_std, s.velocity_std};
}
inline ImuMeasurement to_measurement(const aircraft::ImuSample& s)
{
  return {s.stamp, s.heading, s.yaw_rate, s.heading_std, s.yaw_rate_std, s.roll, s.pitch};
}
inline AirspeedMeasurement to_measurement(const aircraft::AirspeedSample& s)
{
  return {s.stamp, s.airspeed, s.airspeed_std};
}

// Sensors without biases, so the EKF's noise model is exact.
struct UnbiasedSensors {
  aircraft::GnssSensor gnss;
  aircraft::ImuSensor imu;
  aircraft::AirspeedSensor airspeed;

  static aircraft::GnssParams gnss_params()
  {
    aircraft::GnssParams p;
    p.position = {0.5, 0, 0, 0};
    p.altitude = {1.0, 0, 0, 0};
    p.velocity = {0.1, 0, 0, 0};
    return p;
  }
  static aircraft::ImuParams imu_params()
  {
    aircraft::ImuParams p;
    p.heading = {0.01, 0, 0, 0};
    p.yaw_rate = {0.005, 0, 0, 0};
    return p;
  }
  static aircraft::AirspeedParams airspeed_params()
  {
    aircraft::AirspeedParams p;
    p.airspeed = {0.3, 0, 0, 0};
    return p;
  }
  explicit UnbiasedSensors(std::uint64_t seed)
      : gnss(gnss_params(), seed), imu(imu_params(), seed + 1), airspeed(airspeed_params(), seed + 2)
  {
  }
};

// Observe the truth and feed every released measurement to the filter, in release order.
template <class Sensors>
void sense_and_fuse(Sensors& s, const aircraft::TruthState& truth, TrackingEkf& ekf)
{
  s.gnss.observe(truth);
  s.imu.observe(truth);
  s.airspeed.observe(truth);
  for (const auto& m : s.imu.take_released(truth.time)) ekf.process(to_measurement(m));
  for (const auto& m : s.airspeed.take_released(truth.time)) ekf.process(to_measurement(m));
  for (const auto& m : s.gnss.take_released(truth.time)) ekf.process(to_measurement(m));
}

// Truth that follows exactly the EKF's process model with the given noise intensities.
class ProcessModelTruth {
 public:
  ProcessModelTruth(const EkfParams& p, std::uint64_t seed) : p_(p), rng_(seed)
  {
    x_ << 0, 0, 0.5, 19.0, 0.05, 3.0, -2.0;
  }
  void step(double dt)
  {
    auto n = [&](double q) { return std::sqrt(q * dt) * normal_(rng_); };
    x_(kX) += (x_(kV) * std::cos(x_(kPsi)) + x_(kWindX)) * dt + n(p_.q_position);
    x_(kY) += (x_(kV) * std::sin(x_(kPsi)) + x_(kWindY)) * dt + n(p_.q_position);
    x_(kPsi) = wrap_angle(x_(kPsi) + x_(kPsiRate) * dt + n(p_.q_heading));
    x_(kV) += n(p_.q_airspeed);
    x_(kPsiRate) += n(p_.q_yaw_rate);
    x_(kWindX) += n(p_.q_wind);
    x_(kWindY) += n(p_.q_wind);
    t_ += dt;
  }
  const StateVector& state() const { return x_; }
  aircraft::TruthState truth() const
  {
    aircraft::TruthState s;
    s.time = t_;
    s.x = x_(kX);
    s.y = x_(kY);
    s.z = 100;
    s.psi = x_(kPsi);
    s.airspeed = x_(kV);
    s.yaw_rate = x_(kPsiRate);
    s.vx = x_(kV) * std::cos(x_(kPsi)) + x_(kWindX);
    s.vy = x_(kV) * std::sin(x_(kPsi)) + x_(kWindY);
    s.wind_x = x_(kWindX);
    s.wind_y = x_(kWindY);
    return s;
  }

 private:
  EkfParams p_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  StateVector x_;
  double t_ = 0.0;
};

inline StateVector error(const StateVector& truth, const StateVector& estimate)
{
  StateVector e = truth - estimate;
  e(kPsi) = wrap_angle(e(kPsi));
  return e;
}

}  // namespace curvetrack::estimation::testing
