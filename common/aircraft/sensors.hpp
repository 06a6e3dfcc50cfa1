// Simulated sensors: GNSS, IMU/AHRS and airspeed, each with its own rate, white noise, bias
// (constant and/or random walk) and latency, seeded. A measurement is stamped at its true
// sampling time and *released* only after the latency, as a real receiver delivers it; the
// output structs are shaped like idl/Gnss.idl, Imu.idl and Airspeed.idl (the sim service maps
// them to the DDS types, stamp in seconds of sim time).
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "aircraft/simulated_vehicle.hpp"

namespace curvetrack::aircraft {

struct GnssSample {
  double stamp = 0.0;  // measurement time [s]
  bool fix = true;
  double x = 0.0, y = 0.0, z = 0.0;     // ENU [m]
  double vx = 0.0, vy = 0.0, vz = 0.0;  // ENU [m/s]
  double position_std = 0.0, velocity_std = 0.0;  // the white-noise 1-sigma per axis
};

struct ImuSample {
  double stamp = 0.0;
  double heading = 0.0;   // ENU, (-pi, pi] [rad]
  double roll = 0.0, pitch = 0.0;
  double yaw_rate = 0.0;  // [rad/s]
  double heading_std = 0.0, yaw_rate_std = 0.0;
};

struct AirspeedSample {
  double stamp = 0.0;
  double airspeed = 0.0;
  double airspeed_std = 0.0;
};

// Additive error of one measured quantity: white + bias, bias = constant + initial draw + random walk.
struct SensorNoise {
  double white_std = 0.0;         // [unit]
  double bias = 0.0;              // constant offset [unit]
  double bias_std = 0.0;          // 1-sigma of a random offset drawn at each reset [unit]
  double bias_random_walk = 0.0;  // [unit / sqrt(s)]
  void validate(const char* name) const;
};

struct GnssParams {
  double rate = 5.0;      // [Hz]
  double latency = 0.1;   // [s]
  SensorNoise position{0.5, 0.0, 0.0, 0.02};  // horizontal, per axis [m]
  SensorNoise altitude{1.0, 0.0, 0.0, 0.03};  // [m]
  SensorNoise velocity{0.1, 0.0, 0.0, 0.0};   // per axis [m/s]
  void validate() const;
};

struct ImuParams {
  double rate = 100.0;    // [Hz]
  double latency = 0.005; // [s]
  SensorNoise heading{0.01, 0.0, 0.0, 0.0005};   // AHRS heading [rad]
  SensorNoise attitude{0.005, 0.0, 0.0, 0.0};    // roll and pitch [rad]
  SensorNoise yaw_rate{0.005, 0.0, 0.002, 0.0};  // [rad/s]
  void validate() const;
};

struct AirspeedParams {
  double rate = 20.0;    // [Hz]
  double latency = 0.02; // [s]
  SensorNoise airspeed{0.3, 0.0, 0.0, 0.0};  // [m/s]
  void validate() const;
};

namespace detail {

// One noisy channel with its own bias state.
class NoisyChannel {
 public:
  explicit NoisyChannel(SensorNoise n = {}) : noise_(n) {}
  void reset(std::mt19937_64& rng);
  double sample(double truth, double dt_since_last, std::mt19937_64& rng);
  double bias() const { return bias_; }

 private:
  SensorNoise noise_;
  double bias_ = 0.0;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// Sampling clock plus the latency queue shared by every sensor.
template <class Sample>
class Timeline {
 public:
  Timeline(double rate, double latency) : period_(1.0 / rate), latency_(latency) {}
  void reset(double t0) { next_ = t0; last_ = t0; pending_.clear(); }
  // True when a sample is due at time t; then `elapsed` is the time since the previous sample.
  bool due(double t, double& elapsed)
  {
    if (t + 1e-9 < next_) return false;
    elapsed = t - last_;
    last_ = t;
    next_ += period_;
    if (next_ <= t) next_ = t + period_;  // after a long pause, do not burst
    return true;
  }
  void push(const Sample& s) { pending_.push_back(s); }
  std::vector<Sample> take_released(double now)
  {
    std::vector<Sample> out;
    while (!pending_.empty() && pending_.front().stamp + latency_ <= now + 1e-9) {
      out.push_back(pending_.front());
      pending_.pop_front();
    }
    return out;
  }
  double latency() const { return latency_; }

 private:
  double period_, latency_;
  double next_ = 0.0, last_ = 0.0;
  std::deque<Sample> pending_;
};

}  // namespace detail

class GnssSensor {
 public:
  GnssSensor(GnssParams params, std::uint64_t seed);
  void reset(double t0 = 0.0);
  // Call once per sim step with the current truth; samples when due.
  void observe(const TruthState& truth);
  // Measurements whose latency has elapsed by `now`, oldest first.
  std::vector<GnssSample> take_released(double now) { return timeline_.take_released(now); }
  // A dropout: while unavailable the receiver still reports, with fix = false.
  void set_available(bool available) { available_ = available; }
  bool available() const { return available_; }
  const GnssParams& params() const { return params_; }

 private:
  GnssParams params_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  detail::NoisyChannel px_, py_, pz_, vx_, vy_, vz_;
  detail::Timeline<GnssSample> timeline_;
  bool available_ = true;
};

class ImuSensor {
 public:
  ImuSensor(ImuParams params, std::uint64_t seed);
  void reset(double t0 = 0.0);
  void observe(const TruthState& truth);
  std::vector<ImuSample> take_released(double now) { return timeline_.take_released(now); }
  const ImuParams& params() const { return params_; }

 private:
  ImuParams params_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  detail::NoisyChannel heading_, roll_, pitch_, yaw_rate_;
  detail::Timeline<ImuSample> timeline_;
};

class AirspeedSensor {
 public:
  AirspeedSensor(AirspeedParams params, std::uint64_t seed);
  void reset(double t0 = 0.0);
  void observe(const TruthState& truth);
  std::vector<AirspeedSample> take_released(double now) { return timeline_.take_released(now); }
  const AirspeedParams& params() const { return params_; }

 private:
  AirspeedParams params_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  detail::NoisyChannel airspeed_;
  detail::Timeline<AirspeedSample> timeline_;
};

}  // namespace curvetrack::aircraft
