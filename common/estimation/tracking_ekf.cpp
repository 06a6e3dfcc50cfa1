#include "estimation/tracking_ekf.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/angles.hpp"
#include "estimation/chi_square.hpp"

namespace curvetrack::estimation {

void EkfParams::validate() const
{
  auto require = [](bool ok, const char* field, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("ekf parameter ") + field + ": " + what);
  };
  auto nonneg = [&](double v, const char* field) { require(std::isfinite(v) && v >= 0, field, "must be finite and >= 0"); };
  auto positive = [&](double v, const char* field) { require(std::isfinite(v) && v > 0, field, "must be finite and > 0"); };
  nonneg(q_position, "q_position");
  nonneg(q_heading, "q_heading");
  positive(q_airspeed, "q_airspeed");
  positive(q_yaw_rate, "q_yaw_rate");
  nonneg(q_wind, "q_wind");
  positive(init_heading_std, "init_heading_std");
  positive(init_airspeed_std, "init_airspeed_std");
  positive(init_yaw_rate_std, "init_yaw_rate_std");
  positive(init_wind_std, "init_wind_std");
  positive(min_position_std, "min_position_std");
  positive(min_velocity_std, "min_velocity_std");
  positive(min_heading_std, "min_heading_std");
  positive(min_yaw_rate_std, "min_yaw_rate_std");
  positive(min_airspeed_std, "min_airspeed_std");
  require(std::isfinite(gate_probability) && gate_probability > 0.5 && gate_probability < 1.0, "gate_probability",
          "must be in (0.5, 1)");
  nonneg(history_horizon, "history_horizon");
  require(std::isfinite(max_predict_step) && max_predict_step > 0 && max_predict_step <= 1.0, "max_predict_step",
          "must be in (0, 1] s");
  positive(gnss_timeout, "gnss_timeout");
  positive(failed_position_std, "failed_position_std");
  require(max_consecutive_gnss_rejections >= 1, "max_consecutive_gnss_rejections", "must be >= 1");
  require(max_consecutive_imu_rejections >= 1, "max_consecutive_imu_rejections", "must be >= 1");
}

double air_heading_offset(double roll, double pitch)
{
  if (!std::isfinite(roll) || !std::isfinite(pitch) || std::abs(roll) > 1.4 || std::abs(pitch) > 1.4) return 0.0;
  const double alpha = std::atan(std::tan(pitch) / std::cos(roll));
  // Body air velocity (cos alpha, 0, sin alpha) rotated by roll then pitch (NED, before yaw).
  const double north = std::cos(pitch) * std::cos(alpha) + std::sin(pitch) * std::cos(roll) * std::sin(alpha);
  const double east = -std::sin(roll) * std::sin(alpha);
  return -std::atan2(east, north);  // NED clockwise -> ENU counter-clockwise
}

std::array<double, kStateSize * kStateSize> Estimate::covariance_row_major() const
{
  std::array<double, kStateSize * kStateSize> out{};
  for (int r = 0; r < kStateSize; ++r)
    for (int c = 0; c < kStateSize; ++c) out[r * kStateSize + c] = P(r, c);
  return out;
}

TrackingEkf::TrackingEkf(EkfParams params) : params_(params)
{
  params_.validate();
  gate_[1] = chi_square_quantile(params_.gate_probability, 1);
  gate_[2] = chi_square_quantile(params_.gate_probability, 2);
}

void TrackingEkf::reset()
{
  initialized_ = false;
  current_ = FilterState{};
  history_.clear();
  counters_ = EkfCounters{};
  last_imu_.reset();
  last_airspeed_.reset();
}

namespace {

bool finite(const GnssMeasurement& m)
{
  return std::isfinite(m.stamp) && (!m.fix || (std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.vx) &&
                                               std::isfinite(m.vy) && std::isfinite(m.position_std) &&
                                               std::isfinite(m.velocity_std)));
}
bool finite(const ImuMeasurement& m)
{
  return std::isfinite(m.stamp) && std::isfinite(m.heading) && std::isfinite(m.yaw_rate) &&
         std::isfinite(m.heading_std) && std::isfinite(m.yaw_rate_std);
}
bool finite(const AirspeedMeasurement& m)
{
  return std::isfinite(m.stamp) && std::isfinite(m.airspeed) && std::isfinite(m.airspeed_std);
}

double stamp_of(const std::variant<GnssMeasurement, ImuMeasurement, AirspeedMeasurement>& m)
{
  return std::visit([](const auto& v) { return v.stamp; }, m);
}

}  // namespace

Outcome TrackingEkf::process(const GnssMeasurement& m)
{
  if (!finite(m)) {
    ++counters_.invalid_rejected;
    return Outcome::kInvalid;
  }
  if (!m.fix) {
    ++counters_.gnss_no_fix;
    return Outcome::kNoFix;
  }
  if (!initialized_) {
    initialise(m);
    return Outcome::kInitialised;
  }
  return process_measurement(m, m.stamp);
}

Outcome TrackingEkf::process(const ImuMeasurement& m)
{
  if (!finite(m)) {
    ++counters_.invalid_rejected;
    return Outcome::kInvalid;
  }
  if (!initialized_) {
    if (!last_imu_ || m.stamp >= last_imu_->stamp) last_imu_ = m;
    return Outcome::kBeforeInit;
  }
  return process_measurement(m, m.stamp);
}

Outcome TrackingEkf::process(const AirspeedMeasurement& m)
{
  if (!finite(m) || m.airspeed < 0) {
    ++counters_.invalid_rejected;
    return Outcome::kInvalid;
  }
  if (!initialized_) {
    if (!last_airspeed_ || m.stamp >= last_airspeed_->stamp) last_airspeed_ = m;
    return Outcome::kBeforeInit;
  }
  return process_measurement(m, m.stamp);
}

void TrackingEkf::initialise(const GnssMeasurement& m)
{
  FilterState s;
  s.t = m.stamp;
  const double pos_std = std::max(m.position_std, params_.min_position_std);
  const double ground_speed = std::hypot(m.vx, m.vy);
  const bool have_imu = last_imu_ && std::abs(last_imu_->stamp - m.stamp) < 1.0;
  const bool have_airspeed = last_airspeed_ && std::abs(last_airspeed_->stamp - m.stamp) < 1.0;
  const double psi = have_imu ? last_imu_->heading : std::atan2(m.vy, m.vx);
  const double v = have_airspeed ? last_airspeed_->airspeed : ground_speed;
  s.x << m.x, m.y, wrap_angle(psi), v, have_imu ? last_imu_->yaw_rate : 0.0, 0.0, 0.0;
  if (params_.estimate_wind && have_imu && have_airspeed) {
    const double air_heading = psi + air_heading_offset(last_imu_->roll, last_imu_->pitch);
    s.x(kWindX) = m.vx - v * std::cos(air_heading);
    s.x(kWindY) = m.vy - v * std::sin(air_heading);
  }
  const double psi_std = have_imu ? std::max(last_imu_->heading_std, params_.min_heading_std) * 3 : params_.init_heading_std;
  const double v_std = have_airspeed ? std::max(last_airspeed_->airspeed_std, params_.min_airspeed_std) * 3
                                     : params_.init_airspeed_std;
  const double wind_std = params_.estimate_wind ? params_.init_wind_std : 0.0;
  s.P.diagonal() << pos_std * pos_std, pos_std * pos_std, psi_std * psi_std, v_std * v_std,
      params_.init_yaw_rate_std * params_.init_yaw_rate_std, wind_std * wind_std, wind_std * wind_std;
  s.last_gnss = m.stamp;
  if (have_imu) s.air_heading_offset = air_heading_offset(last_imu_->roll, last_imu_->pitch);
  current_ = s;
  history_.clear();
  initialized_ = true;
  ++counters_.gnss_accepted;
}

void TrackingEkf::predict(FilterState& s, double t) const
{
  const double qc[kStateSize] = {params_.q_position, params_.q_position, params_.q_heading, params_.q_airspeed,
                                 params_.q_yaw_rate, params_.estimate_wind ? params_.q_wind : 0.0,
                                 params_.estimate_wind ? params_.q_wind : 0.0};
  while (s.t < t) {
    const double dt = std::min(params_.max_predict_step, t - s.t);
    const double psi = s.x(kPsi), v = s.x(kV);
    const double c = std::cos(psi + s.air_heading_offset), sn = std::sin(psi + s.air_heading_offset);
    StateMatrix A = StateMatrix::Zero();
    A(kX, kPsi) = -v * sn;
    A(kX, kV) = c;
    A(kX, kWindX) = 1;
    A(kY, kPsi) = v * c;
    A(kY, kV) = sn;
    A(kY, kWindY) = 1;
    A(kPsi, kPsiRate) = 1;
    // Second-order Taylor of exp(A dt) and of the discrete process noise (Van Loan series).
    const StateMatrix F = StateMatrix::Identity() + A * dt + 0.5 * A * A * dt * dt;
    StateMatrix Qc = StateMatrix::Zero();
    for (int i = 0; i < kStateSize; ++i) Qc(i, i) = qc[i];
    const StateMatrix Qd = Qc * dt + 0.5 * (A * Qc + Qc * A.transpose()) * dt * dt +
                           A * Qc * A.transpose() * (dt * dt * dt / 3.0);
    // State: midpoint heading for the position increment (exact for constant turn rate to O(dt^3)).
    const double psi_mid = psi + s.air_heading_offset + 0.5 * s.x(kPsiRate) * dt;
    s.x(kX) += (v * std::cos(psi_mid) + s.x(kWindX)) * dt;
    s.x(kY) += (v * std::sin(psi_mid) + s.x(kWindY)) * dt;
    s.x(kPsi) = wrap_angle(psi + s.x(kPsiRate) * dt);
    s.P = F * s.P * F.transpose() + Qd;
    s.P = 0.5 * (s.P + s.P.transpose());
    s.t += dt;
  }
}

template <int M>
bool TrackingEkf::update(FilterState& s, const Eigen::Matrix<double, M, 1>& y,
                         const Eigen::Matrix<double, M, kStateSize>& H, const Eigen::Matrix<double, M, M>& R) const
{
  const Eigen::Matrix<double, M, M> S = H * s.P * H.transpose() + R;
  const Eigen::LDLT<Eigen::Matrix<double, M, M>> ldlt(S);
  const double nis = y.dot(ldlt.solve(y));
  if (!(nis <= gate_[M])) return false;
  const Eigen::Matrix<double, kStateSize, M> K = ldlt.solve(H * s.P).transpose();
  s.x += K * y;
  s.x(kPsi) = wrap_angle(s.x(kPsi));
  const StateMatrix IKH = StateMatrix::Identity() - K * H;
  s.P = IKH * s.P * IKH.transpose() + K * R * K.transpose();  // Joseph form: stays symmetric PSD
  s.P = 0.5 * (s.P + s.P.transpose());
  return true;
}

TrackingEkf::Fuse TrackingEkf::fuse_gnss(FilterState& s, const GnssMeasurement& m) const
{
  const double sp = std::max(m.position_std, params_.min_position_std);
  const double sv = std::max(m.velocity_std, params_.min_velocity_std);
  Eigen::Matrix<double, 2, kStateSize> H = Eigen::Matrix<double, 2, kStateSize>::Zero();
  H(0, kX) = 1;
  H(1, kY) = 1;
  const Eigen::Matrix2d Rp = Eigen::Matrix2d::Identity() * sp * sp;
  const Eigen::Vector2d yp(m.x - s.x(kX), m.y - s.x(kY));
  const bool position_ok = update<2>(s, yp, H, Rp);
  if (position_ok) {
    s.last_gnss = m.stamp;
    s.consecutive_gnss_rejections = 0;
  } else if (++s.consecutive_gnss_rejections >= params_.max_consecutive_gnss_rejections) {
    // The filter, not the receiver, is wrong: restart position from the fix, keep the rest.
    s.x(kX) = m.x;
    s.x(kY) = m.y;
    s.P.row(kX).setZero();
    s.P.col(kX).setZero();
    s.P.row(kY).setZero();
    s.P.col(kY).setZero();
    s.P(kX, kX) = s.P(kY, kY) = sp * sp;
    s.last_gnss = m.stamp;
    s.consecutive_gnss_rejections = 0;
    return Fuse::kReinitialised;
  }
  // Ground velocity: h = v (cos psi, sin psi) + wind.
  const double air_heading = s.x(kPsi) + s.air_heading_offset;
  const double c = std::cos(air_heading), sn = std::sin(air_heading), v = s.x(kV);
  Eigen::Matrix<double, 2, kStateSize> Hv = Eigen::Matrix<double, 2, kStateSize>::Zero();
  Hv(0, kPsi) = -v * sn;
  Hv(0, kV) = c;
  Hv(0, kWindX) = 1;
  Hv(1, kPsi) = v * c;
  Hv(1, kV) = sn;
  Hv(1, kWindY) = 1;
  const Eigen::Vector2d yv(m.vx - (v * c + s.x(kWindX)), m.vy - (v * sn + s.x(kWindY)));
  const bool velocity_ok = update<2>(s, yv, Hv, Eigen::Matrix2d::Identity() * sv * sv);
  return position_ok && velocity_ok ? Fuse::kAccepted : Fuse::kOutlier;
}

TrackingEkf::Fuse TrackingEkf::fuse_imu(FilterState& s, const ImuMeasurement& m) const
{
  // Heading and yaw rate are two 1-dof updates, each gated on its own innovation: a rejected
  // channel does not keep the other from being fused. The sample counts as an outlier if either
  // was gated out, and so does the recovery: the channels are coupled through psi' = psi_rate
  // (a stale rate drives the heading prediction off, and the heading update then fails too), so
  // a run of samples with either channel failing restarts both. Restarting only the rate would
  // not do: once the rate is accepted again the heading error stays frozen against the heading's
  // small variance (a 0.8 rad/s step at q_yaw_rate 0.2 left it 0.06 rad off, for good). Restarting a
  // channel that was fine costs nothing: both are measured directly, with no bias states.
  const double sh = std::max(m.heading_std, params_.min_heading_std);
  const double sr = std::max(m.yaw_rate_std, params_.min_yaw_rate_std);
  Eigen::Matrix<double, 1, kStateSize> H = Eigen::Matrix<double, 1, kStateSize>::Zero();
  H(0, kPsi) = 1;
  const bool heading_ok = update<1>(s, Eigen::Matrix<double, 1, 1>(wrap_angle(m.heading - s.x(kPsi))), H,
                                    Eigen::Matrix<double, 1, 1>(sh * sh));
  H.setZero();
  H(0, kPsiRate) = 1;
  const bool rate_ok = update<1>(s, Eigen::Matrix<double, 1, 1>(m.yaw_rate - s.x(kPsiRate)), H,
                                 Eigen::Matrix<double, 1, 1>(sr * sr));
  s.air_heading_offset = air_heading_offset(m.roll, m.pitch);
  if (heading_ok && rate_ok) {
    s.consecutive_imu_rejections = 0;
    return Fuse::kAccepted;
  }
  if (++s.consecutive_imu_rejections < params_.max_consecutive_imu_rejections) return Fuse::kOutlier;
  // The filter lost the manoeuvre: restart heading and yaw rate at the sample (uncorrelated
  // with the rest, at the measurement's variance), keep position, airspeed and wind.
  s.x(kPsi) = wrap_angle(m.heading);
  s.x(kPsiRate) = m.yaw_rate;
  for (int i : {kPsi, kPsiRate}) {
    s.P.row(i).setZero();
    s.P.col(i).setZero();
  }
  s.P(kPsi, kPsi) = sh * sh;
  s.P(kPsiRate, kPsiRate) = sr * sr;
  s.consecutive_imu_rejections = 0;
  return Fuse::kReinitialised;
}

TrackingEkf::Fuse TrackingEkf::fuse(FilterState& s, const Measurement& m) const
{
  predict(s, stamp_of(m));
  if (const auto* g = std::get_if<GnssMeasurement>(&m)) return fuse_gnss(s, *g);
  if (const auto* imu = std::get_if<ImuMeasurement>(&m)) return fuse_imu(s, *imu);
  const auto& a = std::get<AirspeedMeasurement>(m);
  Eigen::Matrix<double, 1, kStateSize> H = Eigen::Matrix<double, 1, kStateSize>::Zero();
  H(0, kV) = 1;
  const double sa = std::max(a.airspeed_std, params_.min_airspeed_std);
  return update<1>(s, Eigen::Matrix<double, 1, 1>(a.airspeed - s.x(kV)), H, Eigen::Matrix<double, 1, 1>(sa * sa))
             ? Fuse::kAccepted
             : Fuse::kOutlier;
}

void TrackingEkf::count(const Measurement& m, Fuse f)
{
  if (f == Fuse::kOutlier) ++counters_.outliers_rejected;
  if (f == Fuse::kReinitialised) {
    if (std::holds_alternative<GnssMeasurement>(m)) ++counters_.gnss_reinitialisations;
    else ++counters_.imu_reinitialisations;  // airspeed has no recovery (1 state, no coupling)
  }
  if (f == Fuse::kAccepted) {
    if (std::holds_alternative<GnssMeasurement>(m)) ++counters_.gnss_accepted;
    else if (std::holds_alternative<ImuMeasurement>(m)) ++counters_.imu_accepted;
    else ++counters_.airspeed_accepted;
  }
}

Outcome TrackingEkf::process_measurement(const Measurement& m, double stamp)
{
  if (stamp >= current_.t) {
    Entry e{m, current_};
    const Fuse f = fuse(current_, m);
    history_.push_back(std::move(e));
    count(m, f);
    prune();
    if (f == Fuse::kReinitialised) return Outcome::kReinitialised;
    return f == Fuse::kOutlier ? Outcome::kOutlier : Outcome::kFused;
  }
  // Late: find the first fused measurement stamped after this one and restore the filter before it.
  if (stamp < current_.t - params_.history_horizon) {
    ++counters_.too_old_rejected;
    return Outcome::kTooOld;
  }
  auto it = std::upper_bound(history_.begin(), history_.end(), stamp,
                             [](double t, const Entry& e) { return t < stamp_of(e.m); });
  if (it == history_.end() || it->before.t > stamp) {
    ++counters_.too_old_rejected;
    return Outcome::kTooOld;
  }
  FilterState s = it->before;
  Entry inserted{m, s};
  const Fuse f = fuse(s, m);
  it = history_.insert(it, std::move(inserted));
  for (++it; it != history_.end(); ++it) {
    it->before = s;
    fuse(s, it->m);  // outcomes of re-fused measurements were counted when they first arrived
  }
  current_ = s;
  count(m, f);
  ++counters_.late_reprocessed;
  prune();
  if (f == Fuse::kReinitialised) return Outcome::kReinitialised;
  return f == Fuse::kOutlier ? Outcome::kOutlier : Outcome::kFusedLate;
}

void TrackingEkf::prune()
{
  const double cutoff = current_.t - params_.history_horizon;
  while (history_.size() > 1 && stamp_of(history_.front().m) < cutoff) history_.pop_front();
}

Estimate TrackingEkf::make_estimate(const FilterState& s, double t) const
{
  FilterState p = s;
  predict(p, t);
  Estimate e;
  e.stamp = t;
  e.x = p.x;
  e.P = p.P;
  const double vx = p.x(kV) * std::cos(p.x(kPsi) + p.air_heading_offset) + p.x(kWindX);
  const double vy = p.x(kV) * std::sin(p.x(kPsi) + p.air_heading_offset) + p.x(kWindY);
  e.ground_speed = std::hypot(vx, vy);
  e.course = std::atan2(vy, vx);
  const double pos_std = std::sqrt(std::max(p.P(kX, kX), p.P(kY, kY)));
  if (!(pos_std <= params_.failed_position_std) || !p.x.allFinite()) e.status = EstimateStatus::kFailed;
  else if (t - p.last_gnss > params_.gnss_timeout) e.status = EstimateStatus::kDegraded;
  else e.status = EstimateStatus::kOk;
  return e;
}

std::optional<Estimate> TrackingEkf::estimate_at(double t) const
{
  if (!initialized_ || !std::isfinite(t)) return std::nullopt;
  if (t >= current_.t) return make_estimate(current_, t);
  // Inside the history: the posterior after the last measurement stamped <= t.
  auto it = std::upper_bound(history_.begin(), history_.end(), t,
                             [](double tt, const Entry& e) { return tt < stamp_of(e.m); });
  if (it == history_.end()) return make_estimate(current_, t);  // unreachable: t < newest stamp
  if (it->before.t > t) return std::nullopt;
  return make_estimate(it->before, t);
}

EstimateStatus TrackingEkf::status_at(double t) const
{
  if (!initialized_) return EstimateStatus::kInitializing;
  const auto e = estimate_at(std::max(t, current_.t));
  return e ? e->status : EstimateStatus::kInitializing;
}

}  // namespace curvetrack::estimation
