// Cuts a closed loop into integral-reinforcement samples (docs/algorithm.md section 7): over each
// interval of length T, rho = int_t^{t+T} E + U dtau, with E by the trapezoid between two steps and
// U held over each step (zero-order hold, as the command is). The one implementation of that
// integral: the offline trainer (learning/closed_loop.cpp) and the onboard controller
// (services/controller) both feed it, so the same flight gives both the same samples.
//
// Contract:
// - step() is called once per control step, in time order, with the step's error, its state cost E,
//   the input cost U of the command applied from this step to the next, and the policy version and
//   episode that fly it. It returns the sample that closes at this step, if one does.
// - An interval closes at the first step at least T after it opened (1 us slack for stamp rounding);
//   the next one opens `spacing` after the last one opened (back to back when spacing <= T).
// - An open interval is dropped, never emitted, when time does not advance, a step gap exceeds
//   max_step_gap, or the version or episode changes; the next one opens at once. abandon() drops it
//   on the caller's word (a safe command, a policy recomputation, a new path or episode).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>

#include "learning/irl_sample.hpp"

namespace curvetrack::learning {

struct IrlSamplerParams {
  std::int64_t interval_ns = 100'000'000;  // T
  std::int64_t spacing_ns = 0;             // between interval starts; <= T: back to back
  std::int64_t max_step_gap_ns =
      std::numeric_limits<std::int64_t>::max();  // a longer gap between two steps drops the interval

  void validate() const;  // throws std::invalid_argument: T <= 0, spacing < 0, gap <= 0
};

struct ClosedInterval {
  IrlSample sample;  // policy_version: the version that flew it; interval: its actual length [s]
  std::uint32_t episode = 0;
};

struct SamplerStep {
  std::optional<ClosedInterval> closed;  // the sample that closed at this step
  bool dropped = false;                  // an open interval was dropped at this step (gap, version, episode)
};

class IrlSampler {
 public:
  explicit IrlSampler(IrlSamplerParams params);  // validates

  SamplerStep step(std::int64_t t_ns, const Eigen::Vector3d& error, double state_cost, double input_cost,
                   std::uint32_t version, std::uint32_t episode);

  // Drops the open interval; true if one was open. restart_schedule: the next interval opens at the
  // next step (otherwise at the spacing after the last start, as if this one had closed).
  bool abandon(bool restart_schedule);

  bool interval_open() const { return open_; }
  const IrlSamplerParams& params() const { return params_; }

 private:
  IrlSamplerParams params_;
  bool open_ = false;
  bool have_schedule_ = false;  // next_start_ns_ holds
  std::int64_t next_start_ns_ = 0;
  std::int64_t start_ns_ = 0;
  Eigen::Vector3d start_error_ = Eigen::Vector3d::Zero();
  double rho_ = 0.0;
  std::uint32_t version_ = 0;
  std::uint32_t episode_ = 0;
  std::int64_t previous_ns_ = 0;  // the last step (valid while an interval is open)
  double previous_state_cost_ = 0.0;
  double previous_input_cost_ = 0.0;
};

}  // namespace curvetrack::learning
