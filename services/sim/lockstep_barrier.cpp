#include "sim/lockstep_barrier.hpp"

namespace curvetrack::sim {

LockstepBarrier::LockstepBarrier(std::size_t vehicles, Clock::duration timeout)
    : vehicles_(vehicles), timeout_(timeout), first_timeout_(timeout)
{}

void LockstepBarrier::open(std::int64_t stamp_ns, const std::vector<Expectation>& expectations)
{
  stamp_ns_ = stamp_ns;
  awaiting_ = 0;
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    Slot& v = vehicles_[i];
    v.episode = expectations[i].episode;
    v.awaited = expectations[i].awaited;
    v.ready = false;
    if (v.awaited) ++awaiting_;
  }
  ++serial_;
  step_open_ = true;
  delivering_ = true;
}

bool LockstepBarrier::delivered()
{
  delivering_ = false;
  return step_open_ && awaiting_ == 0;
}

LockstepBarrier::Reply LockstepBarrier::offer(std::size_t vehicle, std::int64_t stamp_ns, std::uint32_t episode,
                                              double u_v, double u_w)
{
  Slot& v = vehicles_[vehicle];
  if (!(step_open_ && v.awaited && !v.ready && stamp_ns == stamp_ns_ && episode == v.episode)) {
    ++v.ignored;
    return Reply::kIgnored;
  }
  v.ready = true;
  v.u_v = u_v;
  v.u_w = u_w;
  if (--awaiting_ > 0) return Reply::kAccepted;
  return delivering_ ? Reply::kLastWhileDelivering : Reply::kLast;
}

LockstepBarrier::StepCommands LockstepBarrier::claim()
{
  StepCommands commands(vehicles_.size());
  for (std::size_t i = 0; i < vehicles_.size(); ++i) {
    Slot& v = vehicles_[i];
    if (v.awaited && v.ready) commands[i] = std::make_pair(v.u_v, v.u_w);
    v.awaited = false;
  }
  step_open_ = false;
  return commands;
}

void LockstepBarrier::restart_timeout(Clock::time_point now)
{
  watched_ = serial_;
  deadline_ = now + step_timeout();
}

LockstepBarrier::Verdict LockstepBarrier::poll(Clock::time_point now, bool stopping)
{
  if (serial_ != watched_) restart_timeout(now);  // another thread advanced: the new step's own timeout
  if (!step_open_ || delivering_) return Verdict::kWait;
  const bool complete = awaiting_ == 0;
  if (complete || stopping) return Verdict::kRelease;
  if (now < deadline_) return Verdict::kWait;
  for (Slot& v : vehicles_)
    if (v.awaited && !v.ready) ++v.timeouts;
  return Verdict::kReleaseTimedOut;
}

std::vector<std::size_t> LockstepBarrier::missing() const
{
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < vehicles_.size(); ++i)
    if (vehicles_[i].awaited && !vehicles_[i].ready) out.push_back(i);
  return out;
}

}  // namespace curvetrack::sim
