// The estimator's logic, no DDS: the TrackingEkf fed measurements by their own stamps, restarted
// at sim episodes, with every outcome counted, and the state to publish at a time t.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "estimation/tracking_ekf.hpp"
#include "estimation/vehicle_estimate.hpp"

namespace curvetrack::estimator {

struct EstimatorCounters {
  std::uint64_t gnss_accepted = 0, imu_accepted = 0, airspeed_accepted = 0;
  std::uint64_t late_fused = 0;          // out of order, fused by rolling back
  std::uint64_t too_old_rejected = 0;    // beyond the EKF's history
  std::uint64_t outliers_rejected = 0;   // chi-square gate
  // Gated out too often in a row: GNSS restarted the position, the IMU heading and yaw rate.
  std::uint64_t gnss_reinitialisations = 0, imu_reinitialisations = 0;
  std::uint64_t invalid_rejected = 0;    // non-finite
  std::uint64_t gnss_no_fix = 0;
  std::uint64_t before_init = 0;         // IMU/airspeed before the first GNSS fix (kept for init)
  std::uint64_t before_episode = 0;      // stamped before the current episode start: dropped
  std::uint64_t episodes = 0;
  std::uint64_t states = 0, degraded_states = 0, initializing_states = 0;
};

class Estimator {
 public:
  explicit Estimator(estimation::EkfParams params = {});

  estimation::Outcome on_gnss(const estimation::GnssMeasurement& m);
  estimation::Outcome on_imu(const estimation::ImuMeasurement& m);
  estimation::Outcome on_airspeed(const estimation::AirspeedMeasurement& m);
  // A sim reset at t0: the old filter is meaningless (the vehicle jumped); start again and
  // drop measurements stamped before t0.
  void on_episode_start(double t0);

  // The state valid at t. Before the first fix: status INITIALIZING, zeros and a huge covariance.
  estimation::VehicleEstimate state_at(std::int64_t t_ns);

  const EstimatorCounters& counters() const { return counters_; }
  const estimation::TrackingEkf& ekf() const { return ekf_; }

 private:
  template <class M>
  estimation::Outcome feed(const M& m);
  void count(estimation::Outcome o, int sensor);

  estimation::TrackingEkf ekf_;
  double episode_start_ = -1e300;
  EstimatorCounters counters_;
};

}  // namespace curvetrack::estimator
