// Extended Kalman filter over the state of idl/VehicleState.idl's covariance,
//   x = (x, y, psi, v, psi_rate, wind_x, wind_y)   (ENU; v = airspeed),
// with the process model of the kinematic vehicle (46) plus wind:
//   x' = v cos psi + wind_x,  y' = v sin psi + wind_y,  psi' = psi_rate,
//   v' = 0, psi_rate' = 0, wind' = 0   (each driven by white noise of the given intensity).
// Measurements: GNSS position and ground velocity (h = (x, y) and (v cos psi + wx, v sin psi + wy)),
// IMU heading and yaw rate, airspeed; wind is observable from ground velocity vs airspeed/heading.
// psi is the yaw (what the AHRS measures). In a bank the air velocity does not point along the
// nose: the angle of attack, rolled sideways, gives it a lateral part of v sin(alpha) sin(phi)
// (1.6 m/s at 19 m/s and 25 deg of bank on the Aerosonde). So every cos/sin psi above is taken
// at psi + delta, with delta the horizontal angle between nose and air velocity computed from
// the IMU's latest roll and pitch for level flight (tan alpha = tan theta / cos phi, beta = 0);
// delta = 0 when the IMU sends no attitude. Without it the wind states absorb the difference
// in every turn and the position lags by metres.
//
// Time: every measurement is fused at its own stamp. In-order ones predict to the stamp and
// update. Late ones (stamp before the newest fused stamp, e.g. GNSS with 0.1 s latency behind
// 100 Hz IMU) roll the filter back to the snapshot before their stamp and re-fuse everything
// after it, if the stamp is within `history_horizon`; older ones are rejected and counted.
// Every update is chi-square gated (probability `gate_probability`) and outliers are counted.
// A sensor gated out many times in a row means the filter, not the sensor, is wrong (it lost
// track of a manoeuvre its random-walk model could not follow): GNSS then restarts the position
// at the fix, the IMU restarts heading and yaw rate at the sample (cf. PX4 EKF2's resets on
// innovation-test failure). Without this the filter can lock itself out of a sensor for good.
// Without an accepted GNSS fix for `gnss_timeout` the estimate is DEGRADED (the prediction keeps
// running, the covariance grows); a covariance beyond `failed_position_std` is FAILED.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <variant>

#include "estimation/measurements.hpp"

namespace curvetrack::estimation {

constexpr int kStateSize = 7;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;
using StateMatrix = Eigen::Matrix<double, kStateSize, kStateSize>;
enum StateIndex : int { kX = 0, kY = 1, kPsi = 2, kV = 3, kPsiRate = 4, kWindX = 5, kWindY = 6 };

// Values of idl/VehicleState.idl's status.
enum class EstimateStatus : std::uint8_t { kOk = 0, kDegraded = 1, kInitializing = 2, kFailed = 3 };

struct EkfParams {
  // Process noise spectral densities.
  double q_position = 0.01;  // [m^2/s]   unmodelled lateral motion (sideslip, alpha in a bank)
  double q_heading = 1e-5;   // [rad^2/s]
  // The three below are tuned on the 6-DOF sim in Dryden turbulence (docs/aircraft.md): gusts
  // move airspeed, yaw rate and wind faster than a "slowly varying" model would allow, and a
  // too-small q there gets good GNSS fixes gated out as outliers.
  double q_airspeed = 0.5;   // [m^2/s^3]
  // A yaw acceleration a passes the 1-dof gate at IMU period dt only while a^2 dt / q < 12.1,
  // i.e. a < sqrt(12.1 q / dt). The 6-DOF Aerosonde flown bang-bang reaches 9.8 rad/s^2 (0.88
  // rad/s swings); at 50 Hz, 0.2 allowed 11 rad/s^2 (7.8 with one sample lost), 1.0 allows 25
  // (17). The rate is measured directly, so this costs little: heading RMSE on the S-turns
  // 0.0033 -> 0.0035 rad, position and wind unchanged.
  double q_yaw_rate = 1.0;   // [rad^2/s^3]
  double q_wind = 0.2;       // [m^2/s^3] ~ 2 sigma^2 / (L/V) of light Dryden turbulence
  bool estimate_wind = true; // false: wind states pinned at 0 with no uncertainty
  // Initial 1-sigma of the states not measured at initialisation.
  double init_heading_std = 0.3;   // [rad] (when no IMU heading is known yet)
  double init_airspeed_std = 2.0;  // [m/s]
  double init_yaw_rate_std = 0.2;  // [rad/s]
  double init_wind_std = 5.0;      // [m/s]
  // Floors on the per-message noise figures (a sensor reporting std = 0 must not be trusted infinitely).
  double min_position_std = 0.1;   // [m]
  double min_velocity_std = 0.05;  // [m/s]
  double min_heading_std = 0.003;  // [rad]
  double min_yaw_rate_std = 0.001; // [rad/s]
  double min_airspeed_std = 0.1;   // [m/s]
  double gate_probability = 0.9995;  // chi-square gate per update
  double history_horizon = 1.0;      // how late a measurement may be and still be fused [s]
  double max_predict_step = 0.02;    // Euler sub-step of the prediction [s]
  double gnss_timeout = 1.0;         // no accepted GNSS for this long -> DEGRADED [s]
  double failed_position_std = 500.0;  // position 1-sigma beyond this -> FAILED [m]
  int max_consecutive_gnss_rejections = 10;  // then re-initialise position at the fix (the filter was wrong)
  // IMU samples in a row with the heading or the yaw-rate update gated out, then heading and
  // yaw rate are re-initialised at the sample. 5 = 0.05 s at the sim's 100 Hz, 0.1 s at 50 Hz:
  // long enough that chance rejections never chain (a sample fails by chance with p ~ 2 x
  // (1 - gate_probability) = 1e-3, 5 in a row ~ 1e-15), short enough that the heading, dead-
  // reckoned on a rate up to ~1 rad/s stale (the observed +-0.9 rad/s swings), drifts <= 0.1 rad.
  int max_consecutive_imu_rejections = 5;

  void validate() const;  // throws std::invalid_argument naming the field
};

struct EkfCounters {
  std::uint64_t gnss_accepted = 0, imu_accepted = 0, airspeed_accepted = 0;
  std::uint64_t outliers_rejected = 0;   // chi-square gate, any sensor / component
  std::uint64_t late_reprocessed = 0;    // late measurements fused by rolling back
  std::uint64_t too_old_rejected = 0;    // older than the history horizon
  std::uint64_t invalid_rejected = 0;    // non-finite values or stamps
  std::uint64_t gnss_no_fix = 0;         // fix = false messages
  std::uint64_t gnss_reinitialisations = 0;
  std::uint64_t imu_reinitialisations = 0;  // heading + yaw rate restarted at an IMU sample
};

// delta: the ENU heading of the horizontal air velocity minus the yaw, for level flight at
// roll phi and pitch theta with zero sideslip.
double air_heading_offset(double roll, double pitch);

struct Estimate {
  double stamp = 0.0;
  StateVector x = StateVector::Zero();
  StateMatrix P = StateMatrix::Zero();
  EstimateStatus status = EstimateStatus::kInitializing;
  double course = 0.0;        // ground-velocity direction, ENU [rad]
  double ground_speed = 0.0;  // [m/s]
  std::array<double, kStateSize * kStateSize> covariance_row_major() const;
};

// What happened to one measurement. kReinitialised: gated out once too often in a row, so the
// filter restarted the states this sensor measures from it (position for GNSS, heading and yaw
// rate for the IMU); in order or late.
enum class Outcome {
  kFused, kFusedLate, kOutlier, kTooOld, kInvalid, kNoFix, kBeforeInit, kInitialised, kReinitialised
};

class TrackingEkf {
 public:
  explicit TrackingEkf(EkfParams params = {});

  Outcome process(const GnssMeasurement& m);
  Outcome process(const ImuMeasurement& m);
  Outcome process(const AirspeedMeasurement& m);

  // The estimate predicted (or, within the history, looked up and predicted) to time t;
  // nothing before initialisation or for t older than the history.
  std::optional<Estimate> estimate_at(double t) const;
  EstimateStatus status_at(double t) const;

  bool initialized() const { return initialized_; }
  double time() const { return current_.t; }  // newest fused stamp
  const EkfCounters& counters() const { return counters_; }
  const EkfParams& params() const { return params_; }
  std::size_t history_size() const { return history_.size(); }
  void reset();

 private:
  using Measurement = std::variant<GnssMeasurement, ImuMeasurement, AirspeedMeasurement>;
  struct FilterState {
    double t = 0.0;
    StateVector x = StateVector::Zero();
    StateMatrix P = StateMatrix::Zero();
    double last_gnss = -1e300;  // stamp of the last accepted GNSS position
    double air_heading_offset = 0.0;  // delta, from the latest IMU attitude [rad]
    int consecutive_gnss_rejections = 0;
    int consecutive_imu_rejections = 0;  // IMU samples in a row with a channel gated out
  };
  struct Entry {
    Measurement m;
    FilterState before;  // the filter just before fusing m
  };
  // For an IMU sample kOutlier means at least one of its two channels was gated out.
  enum class Fuse { kAccepted, kOutlier, kReinitialised };

  Outcome process_measurement(const Measurement& m, double stamp);
  void initialise(const GnssMeasurement& m);
  void predict(FilterState& s, double t) const;
  Fuse fuse(FilterState& s, const Measurement& m) const;
  Fuse fuse_gnss(FilterState& s, const GnssMeasurement& m) const;
  Fuse fuse_imu(FilterState& s, const ImuMeasurement& m) const;
  template <int M>
  bool update(FilterState& s, const Eigen::Matrix<double, M, 1>& innovation,
              const Eigen::Matrix<double, M, kStateSize>& H, const Eigen::Matrix<double, M, M>& R) const;
  void count(const Measurement& m, Fuse f);
  void prune();
  Estimate make_estimate(const FilterState& s, double t) const;

  EkfParams params_;
  double gate_[3] = {0, 0, 0};  // chi-square thresholds for 1, 2 dof (index = dof)
  bool initialized_ = false;
  FilterState current_;
  std::deque<Entry> history_;
  EkfCounters counters_;
  // Latest IMU/airspeed before initialisation, used to initialise heading, speed, wind.
  std::optional<ImuMeasurement> last_imu_;
  std::optional<AirspeedMeasurement> last_airspeed_;
};

}  // namespace curvetrack::estimation
