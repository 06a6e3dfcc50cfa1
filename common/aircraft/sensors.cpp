#include "aircraft/sensors.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/angles.hpp"

namespace curvetrack::aircraft {

void SensorNoise::validate(const char* name) const
{
  if (!(std::isfinite(white_std) && std::isfinite(bias) && std::isfinite(bias_std) && std::isfinite(bias_random_walk)))
    throw std::invalid_argument(std::string(name) + ": noise parameters must be finite");
  if (white_std < 0 || bias_std < 0 || bias_random_walk < 0)
    throw std::invalid_argument(std::string(name) + ": white_std, bias_std, bias_random_walk must be >= 0");
}

namespace {
void validate_timing(const char* name, double rate, double latency)
{
  if (!(std::isfinite(rate) && rate > 0 && rate <= 1000))
    throw std::invalid_argument(std::string(name) + ": rate must be in (0, 1000] Hz");
  if (!(std::isfinite(latency) && latency >= 0 && latency <= 5))
    throw std::invalid_argument(std::string(name) + ": latency must be in [0, 5] s");
}
}  // namespace

void GnssParams::validate() const
{
  validate_timing("gnss", rate, latency);
  position.validate("gnss.position");
  altitude.validate("gnss.altitude");
  velocity.validate("gnss.velocity");
}

void ImuParams::validate() const
{
  validate_timing("imu", rate, latency);
  heading.validate("imu.heading");
  attitude.validate("imu.attitude");
  yaw_rate.validate("imu.yaw_rate");
}

void AirspeedParams::validate() const
{
  validate_timing("airspeed", rate, latency);
  airspeed.validate("airspeed.airspeed");
}

namespace detail {

void NoisyChannel::reset(std::mt19937_64& rng)
{
  normal_.reset();
  bias_ = noise_.bias + noise_.bias_std * normal_(rng);
}

double NoisyChannel::sample(double truth, double dt, std::mt19937_64& rng)
{
  if (noise_.bias_random_walk > 0 && dt > 0) bias_ += noise_.bias_random_walk * std::sqrt(dt) * normal_(rng);
  return truth + bias_ + noise_.white_std * normal_(rng);
}

}  // namespace detail

namespace {
template <class P>
const P& checked(const P& p)
{
  p.validate();
  return p;
}
}  // namespace

GnssSensor::GnssSensor(GnssParams params, std::uint64_t seed)
    : params_(checked(params)), seed_(seed),
      px_(params_.position), py_(params_.position), pz_(params_.altitude),
      vx_(params_.velocity), vy_(params_.velocity), vz_(params_.velocity),
      timeline_(params_.rate, params_.latency)
{
  reset();
}

void GnssSensor::reset(double t0)
{
  rng_.seed(seed_);
  for (auto* c : {&px_, &py_, &pz_, &vx_, &vy_, &vz_}) c->reset(rng_);
  timeline_.reset(t0);
}

void GnssSensor::observe(const TruthState& truth)
{
  double dt = 0.0;
  if (!timeline_.due(truth.time, dt)) return;
  GnssSample s;
  s.stamp = truth.time;
  s.fix = available_;
  s.position_std = params_.position.white_std;
  s.velocity_std = params_.velocity.white_std;
  // The noise processes advance even without a fix, so a dropout does not change the later stream.
  s.x = px_.sample(truth.x, dt, rng_);
  s.y = py_.sample(truth.y, dt, rng_);
  s.z = pz_.sample(truth.z, dt, rng_);
  s.vx = vx_.sample(truth.vx, dt, rng_);
  s.vy = vy_.sample(truth.vy, dt, rng_);
  s.vz = vz_.sample(truth.vz, dt, rng_);
  if (!available_) s.x = s.y = s.z = s.vx = s.vy = s.vz = 0.0;
  timeline_.push(s);
}

ImuSensor::ImuSensor(ImuParams params, std::uint64_t seed)
    : params_(checked(params)), seed_(seed),
      heading_(params_.heading), roll_(params_.attitude), pitch_(params_.attitude), yaw_rate_(params_.yaw_rate),
      timeline_(params_.rate, params_.latency)
{
  reset();
}

void ImuSensor::reset(double t0)
{
  rng_.seed(seed_);
  for (auto* c : {&heading_, &roll_, &pitch_, &yaw_rate_}) c->reset(rng_);
  timeline_.reset(t0);
}

void ImuSensor::observe(const TruthState& truth)
{
  double dt = 0.0;
  if (!timeline_.due(truth.time, dt)) return;
  ImuSample s;
  s.stamp = truth.time;
  s.heading = wrap_angle(heading_.sample(truth.psi, dt, rng_));
  s.roll = roll_.sample(truth.roll, dt, rng_);
  s.pitch = pitch_.sample(truth.pitch, dt, rng_);
  s.yaw_rate = yaw_rate_.sample(truth.yaw_rate, dt, rng_);
  s.heading_std = params_.heading.white_std;
  s.yaw_rate_std = params_.yaw_rate.white_std;
  timeline_.push(s);
}

AirspeedSensor::AirspeedSensor(AirspeedParams params, std::uint64_t seed)
    : params_(checked(params)), seed_(seed), airspeed_(params_.airspeed), timeline_(params_.rate, params_.latency)
{
  reset();
}

void AirspeedSensor::reset(double t0)
{
  rng_.seed(seed_);
  airspeed_.reset(rng_);
  timeline_.reset(t0);
}

void AirspeedSensor::observe(const TruthState& truth)
{
  double dt = 0.0;
  if (!timeline_.due(truth.time, dt)) return;
  AirspeedSample s;
  s.stamp = truth.time;
  s.airspeed = airspeed_.sample(truth.airspeed, dt, rng_);
  s.airspeed_std = params_.airspeed.white_std;
  timeline_.push(s);
}

}  // namespace curvetrack::aircraft
