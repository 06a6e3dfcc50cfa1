#include "time/clock.hpp"

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace curvetrack::time {
namespace {

// Every live clock, so request_shutdown() can wake all sleepers without the caller tracking them.
struct ShutdownRegistry {
  std::mutex mutex;
  std::set<Clock*> clocks;
  bool requested = false;
};

ShutdownRegistry& shutdown_registry()
{
  static ShutdownRegistry* registry = new ShutdownRegistry;  // never destroyed: usable during static teardown
  return *registry;
}

}  // namespace

Clock::Clock(ClockType type) : type_(type)
{
  ShutdownRegistry& r = shutdown_registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.clocks.insert(this);
  shutdown_ = r.requested;
}

Clock::~Clock()
{
  ShutdownRegistry& r = shutdown_registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.clocks.erase(this);
}

bool Clock::sleep_until(const TimePoint& t)
{
  if (!t.is_valid()) throw std::invalid_argument("sleep_until: invalid time point");
  if (t.clock_type() != type_)
    throw std::invalid_argument(std::string("sleep_until: a ") + clock_type_name(t.clock_type()) + " time on a " +
                                clock_type_name(type_) + " clock");
  std::unique_lock<std::mutex> lock(mutex_);
  if (shutdown_) return false;
  ++sleepers_;
  ++sleeps_started_;
  const bool reached = wait_until_locked(t, lock);
  --sleepers_;
  return reached;
}

bool Clock::sleep_for(Duration d)
{
  if (!wait_until_started()) return false;
  return sleep_until(now() + d);
}

bool Clock::wait_until_started()
{
  std::unique_lock<std::mutex> lock(mutex_);
  if (shutdown_ || is_started()) return !shutdown_;
  ++sleepers_;
  ++sleeps_started_;
  cv_.wait(lock, [&] { return shutdown_ || is_started(); });
  --sleepers_;
  return !shutdown_;
}

void Clock::shutdown()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutdown_ = true;
  }
  cv_.notify_all();
}

std::size_t Clock::sleeper_count() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return sleepers_;
}

std::uint64_t Clock::sleeps_started() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return sleeps_started_;
}

bool Clock::is_shutdown() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return shutdown_;
}

TimePoint SteadyClock::now() const
{
  return TimePoint(std::chrono::duration_cast<Duration>(std::chrono::steady_clock::now().time_since_epoch()).count(),
                   ClockType::Steady);
}

bool SteadyClock::wait_until_locked(const TimePoint& t, std::unique_lock<std::mutex>& lock)
{
  const std::chrono::steady_clock::time_point deadline(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(Duration(t.nanoseconds())));
  while (!shutdown_ && std::chrono::steady_clock::now() < deadline) cv_.wait_until(lock, deadline);
  return !shutdown_;
}

TimePoint SystemClock::now() const
{
  return TimePoint(std::chrono::duration_cast<Duration>(std::chrono::system_clock::now().time_since_epoch()).count(),
                   ClockType::System);
}

bool SystemClock::wait_until_locked(const TimePoint& t, std::unique_lock<std::mutex>& lock)
{
  const std::chrono::system_clock::time_point deadline(
      std::chrono::duration_cast<std::chrono::system_clock::duration>(Duration(t.nanoseconds())));
  // Re-checked in a loop: the host's clock may be set while we wait.
  while (!shutdown_ && std::chrono::system_clock::now() < deadline) cv_.wait_until(lock, deadline);
  return !shutdown_;
}

// ---- SimClock ---------------------------------------------------------------------------

struct SimClock::Subscription::Registry {
  std::mutex mutex;  // guards callbacks and next_id
  std::map<std::uint64_t, std::shared_ptr<AdvanceCallback>> callbacks;
  std::uint64_t next_id = 1;
  std::mutex dispatching;  // held while callbacks run, so removal can wait for them
  std::atomic<std::thread::id> dispatch_thread{};

  void remove(std::uint64_t id)
  {
    {
      std::lock_guard<std::mutex> lock(mutex);
      callbacks.erase(id);
    }
    // Wait for a running dispatch (it may hold a copy of the callback), unless we are inside it.
    if (dispatch_thread.load() != std::this_thread::get_id()) std::lock_guard<std::mutex> wait(dispatching);
  }
};

SimClock::Subscription::Subscription(Subscription&& other) noexcept
    : registry_(std::move(other.registry_)), id_(other.id_)
{
  other.id_ = 0;
}

SimClock::Subscription& SimClock::Subscription::operator=(Subscription&& other) noexcept
{
  if (this != &other) {
    reset();
    registry_ = std::move(other.registry_);
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

SimClock::Subscription::~Subscription() { reset(); }

void SimClock::Subscription::reset()
{
  if (id_ == 0) return;
  if (auto registry = registry_.lock()) registry->remove(id_);
  registry_.reset();
  id_ = 0;
}

SimClock::SimClock() : Clock(ClockType::Sim), registry_(std::make_shared<Subscription::Registry>()) {}

SimClock::~SimClock() = default;

TimePoint SimClock::now() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return started_ ? TimePoint(ns_, ClockType::Sim) : TimePoint::invalid(ClockType::Sim);
}

bool SimClock::is_started() const
{
  return started_.load();
}

std::uint64_t SimClock::jump_count() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return jumps_;
}

void SimClock::set_time(std::int64_t nanoseconds)
{
  std::lock_guard<std::mutex> dispatch(dispatch_mutex_);
  TimePoint previous = TimePoint::invalid(ClockType::Sim);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (started_) {
      previous = TimePoint(ns_, ClockType::Sim);
      if (nanoseconds == ns_) return;
      if (nanoseconds < ns_) ++jumps_;
    }
    ns_ = nanoseconds;
    started_ = true;
  }
  cv_.notify_all();

  std::vector<std::shared_ptr<AdvanceCallback>> callbacks;
  {
    std::lock_guard<std::mutex> lock(registry_->mutex);
    for (const auto& [id, cb] : registry_->callbacks) callbacks.push_back(cb);
  }
  if (callbacks.empty()) return;
  std::lock_guard<std::mutex> running(registry_->dispatching);
  registry_->dispatch_thread.store(std::this_thread::get_id());
  const TimePoint now(nanoseconds, ClockType::Sim);
  struct ClearThread {
    Subscription::Registry& r;
    ~ClearThread() { r.dispatch_thread.store(std::thread::id()); }
  } clear{*registry_};
  for (const auto& cb : callbacks) {
    bool still_registered;
    {
      std::lock_guard<std::mutex> lock(registry_->mutex);
      still_registered = false;
      for (const auto& [id, registered] : registry_->callbacks) still_registered |= registered == cb;
    }
    if (still_registered) (*cb)(now, previous);  // skip ones removed by an earlier callback
  }
}

SimClock::Subscription SimClock::on_advance(AdvanceCallback callback)
{
  if (!callback) throw std::invalid_argument("on_advance: empty callback");
  std::lock_guard<std::mutex> lock(registry_->mutex);
  const std::uint64_t id = registry_->next_id++;
  registry_->callbacks.emplace(id, std::make_shared<AdvanceCallback>(std::move(callback)));
  return Subscription(registry_, id);
}

bool SimClock::wait_until_locked(const TimePoint& t, std::unique_lock<std::mutex>& lock)
{
  const std::uint64_t jumps_at_start = jumps_;
  cv_.wait(lock, [&] { return shutdown_ || jumps_ != jumps_at_start || (started_ && ns_ >= t.nanoseconds()); });
  return !shutdown_ && jumps_ == jumps_at_start;
}

// ---- factory and process-wide shutdown ----------------------------------------------------

std::unique_ptr<Clock> make_clock(ClockType type)
{
  switch (type) {
    case ClockType::Steady: return std::make_unique<SteadyClock>();
    case ClockType::System: return std::make_unique<SystemClock>();
    case ClockType::Sim: return std::make_unique<SimClock>();
  }
  throw std::invalid_argument("make_clock: unknown clock type");
}

void request_shutdown()
{
  ShutdownRegistry& r = shutdown_registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.requested = true;
  for (Clock* clock : r.clocks) clock->shutdown();
}

bool shutdown_requested()
{
  ShutdownRegistry& r = shutdown_registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.requested;
}

void clear_shutdown_request()
{
  ShutdownRegistry& r = shutdown_registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.requested = false;
}

}  // namespace curvetrack::time
