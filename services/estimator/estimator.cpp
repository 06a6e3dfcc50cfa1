#include "estimator/estimator.hpp"

#include <cmath>

namespace curvetrack::estimator {

using estimation::Outcome;

Estimator::Estimator(estimation::EkfParams params) : ekf_(params) {}

void Estimator::count(Outcome o, int sensor)
{
  switch (o) {
    case Outcome::kFused:
    case Outcome::kInitialised:
      (sensor == 0 ? counters_.gnss_accepted : sensor == 1 ? counters_.imu_accepted : counters_.airspeed_accepted)++;
      break;
    case Outcome::kFusedLate:
      (sensor == 0 ? counters_.gnss_accepted : sensor == 1 ? counters_.imu_accepted : counters_.airspeed_accepted)++;
      ++counters_.late_fused;
      break;
    case Outcome::kOutlier: ++counters_.outliers_rejected; break;
    case Outcome::kReinitialised:  // not an outlier: the sample was used, to restart the filter
      if (sensor == 0) ++counters_.gnss_reinitialisations;
      else if (sensor == 1) ++counters_.imu_reinitialisations;
      break;
    case Outcome::kTooOld: ++counters_.too_old_rejected; break;
    case Outcome::kInvalid: ++counters_.invalid_rejected; break;
    case Outcome::kNoFix: ++counters_.gnss_no_fix; break;
    case Outcome::kBeforeInit: ++counters_.before_init; break;
  }
}

template <class M>
Outcome Estimator::feed(const M& m)
{
  // A non-finite stamp goes to the EKF, which rejects and counts it as invalid.
  if (std::isfinite(m.stamp) && m.stamp < episode_start_) {
    ++counters_.before_episode;
    return Outcome::kTooOld;
  }
  return ekf_.process(m);
}

Outcome Estimator::on_gnss(const estimation::GnssMeasurement& m)
{
  const Outcome o = feed(m);
  if (!(std::isfinite(m.stamp) && m.stamp < episode_start_)) count(o, 0);
  return o;
}

Outcome Estimator::on_imu(const estimation::ImuMeasurement& m)
{
  const Outcome o = feed(m);
  if (!(std::isfinite(m.stamp) && m.stamp < episode_start_)) count(o, 1);
  return o;
}

Outcome Estimator::on_airspeed(const estimation::AirspeedMeasurement& m)
{
  const Outcome o = feed(m);
  if (!(std::isfinite(m.stamp) && m.stamp < episode_start_)) count(o, 2);
  return o;
}

void Estimator::on_episode_start(double t0)
{
  // Latched: the same EpisodeStart may arrive again (a rematch); only a newer one restarts.
  if (!std::isfinite(t0) || t0 <= episode_start_) return;
  ekf_.reset();
  episode_start_ = t0;
  ++counters_.episodes;
}

estimation::VehicleEstimate Estimator::state_at(std::int64_t t_ns)
{
  const double t = static_cast<double>(t_ns) * 1e-9;
  estimation::VehicleEstimate s;
  s.stamp_ns = t_ns;
  ++counters_.states;
  std::optional<estimation::Estimate> e;
  if (ekf_.initialized()) {
    e = ekf_.estimate_at(t);
    if (!e) e = ekf_.estimate_at(ekf_.time());  // t before the history: the newest we have
  }
  if (!e) {
    s.status = estimation::EstimateStatus::kInitializing;
    for (int i = 0; i < estimation::kStateSize; ++i) s.covariance[i * estimation::kStateSize + i] = 1e6;
    ++counters_.initializing_states;
    return s;
  }
  using namespace estimation;
  s.pose = PlanarPose{e->x(kX), e->x(kY), std::remainder(e->x(kPsi), 2.0 * M_PI)};
  s.v = e->x(kV);
  s.psi_rate = e->x(kPsiRate);
  s.wind = Eigen::Vector2d(e->x(kWindX), e->x(kWindY));
  s.course = e->course;
  s.ground_speed = e->ground_speed;
  s.covariance = e->covariance_row_major();
  s.status = e->status;
  if (s.status == EstimateStatus::kDegraded) ++counters_.degraded_states;
  if (s.status == EstimateStatus::kInitializing) ++counters_.initializing_states;
  return s;
}

}  // namespace curvetrack::estimator
