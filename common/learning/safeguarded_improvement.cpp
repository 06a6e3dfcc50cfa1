#include "learning/safeguarded_improvement.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace curvetrack::learning {

bool TrackingRegion::contains(const Eigen::Vector3d& e) const
{
  return std::abs(e.x()) <= x_e && std::abs(e.y()) <= y_e && std::abs(e.z()) <= psi_e;
}

BatchScore score_batch(const std::vector<IrlSample>& batch, const TrackingRegion& region)
{
  BatchScore s;
  double rho = 0.0, rate = 0.0;
  for (const IrlSample& x : batch) {
    ++s.samples;
    rho += x.rho;
    if (x.interval > 0.0 && region.contains(x.e_start) && region.contains(x.e_end)) {
      ++s.tracking_samples;
      rate += x.rho / x.interval;
    }
  }
  s.cost = s.samples ? rho / static_cast<double>(s.samples) : 0.0;
  s.tracking_rate = s.tracking_samples ? rate / static_cast<double>(s.tracking_samples) : 0.0;
  return s;
}

void SafeguardParams::validate() const
{
  auto need = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("safeguard: ") + what);
  };
  need(std::isfinite(initial_step) && initial_step > 0.0 && initial_step <= 1.0, "initial_step must be in (0, 1]");
  need(std::isfinite(grow) && grow >= 1.0, "grow must be >= 1");
  need(std::isfinite(shrink) && shrink > 0.0 && shrink < 1.0, "shrink must be in (0, 1)");
  need(std::isfinite(min_step) && min_step > 0.0 && min_step <= initial_step, "min_step must be in (0, initial_step]");
  need(std::isfinite(tracking_tolerance) && tracking_tolerance >= 0.0, "tracking_tolerance must be >= 0");
  need(region.x_e > 0.0 && region.y_e > 0.0 && region.psi_e > 0.0, "the tracking region must have positive size");
}

const char* to_string(SafeguardVerdict v)
{
  switch (v) {
    case SafeguardVerdict::kFirst:
      return "first";
    case SafeguardVerdict::kAccepted:
      return "accepted";
    case SafeguardVerdict::kRefused:
      return "refused";
    case SafeguardVerdict::kFinished:
      return "finished";
  }
  return "?";
}

SafeguardedImprovement::SafeguardedImprovement(SafeguardParams params) : params_(params), step_(params.initial_step)
{
  params_.validate();
}

bool SafeguardedImprovement::better(const BatchScore& c, const BatchScore& i, std::string* why) const
{
  std::ostringstream s;
  s.precision(4);
  if (!(c.cost < i.cost)) {
    s << "mean cost per sample " << c.cost << " >= " << i.cost;
    *why = s.str();
    return false;
  }
  if (i.tracking_samples > 0) {
    if (c.tracking_samples == 0) {
      *why = "no sample in the tracking region";
      return false;
    }
    if (c.tracking_rate > (1.0 + params_.tracking_tolerance) * i.tracking_rate) {
      s << "tracking cost rate " << c.tracking_rate << " > " << i.tracking_rate;
      *why = s.str();
      return false;
    }
  }
  return true;
}

SafeguardedImprovement::Decision SafeguardedImprovement::offer(const Eigen::VectorXd& flown, const BatchScore& score,
                                                               const Eigen::VectorXd& fit)
{
  if (flown.size() != fit.size() || (incumbent_ && incumbent_->weights.size() != flown.size()))
    throw std::invalid_argument("safeguard: weight vectors of different sizes");
  Decision d;
  if (!incumbent_) {
    incumbent_ = Incumbent{flown, fit, score};
    d.verdict = SafeguardVerdict::kFirst;
  } else if (better(score, incumbent_->score, &d.reason)) {
    incumbent_ = Incumbent{flown, fit, score};
    ++accepted_;
    step_ = std::min(1.0, step_ * params_.grow);
    d.verdict = SafeguardVerdict::kAccepted;
  } else {
    ++refused_;
    step_ *= params_.shrink;
    if (step_ < params_.min_step) {
      d.verdict = SafeguardVerdict::kFinished;
      d.next = incumbent_->weights;
      d.step = 0.0;
      return d;
    }
    d.verdict = SafeguardVerdict::kRefused;
  }
  d.step = step_;
  d.next = incumbent_->weights + step_ * (incumbent_->fit - incumbent_->weights);
  return d;
}

std::optional<SafeguardedImprovement::State> SafeguardedImprovement::state() const
{
  if (!incumbent_) return std::nullopt;
  return State{incumbent_->weights, incumbent_->fit, incumbent_->score, step_, accepted_, refused_};
}

void SafeguardedImprovement::restore(const State& s)
{
  if (s.incumbent.size() != s.incumbent_fit.size())
    throw std::invalid_argument("safeguard: incumbent and fit of different sizes");
  incumbent_ = Incumbent{s.incumbent, s.incumbent_fit, s.score};
  step_ = s.step;
  accepted_ = s.accepted;
  refused_ = s.refused;
}

}  // namespace curvetrack::learning
