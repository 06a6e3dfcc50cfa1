// One clock interface for wall time and sim time, with sleeping that shutdown can interrupt.
//
//   std::unique_ptr<time::Clock> clock = time::make_clock(use_sim_time ? ClockType::Sim : ClockType::Steady);
//   // with sim time, the DDS layer's /clock subscription calls sim_clock.set_time(ns)
//   while (clock->sleep_until(next)) { ... }   // false once shut down
//
// Shutdown: Clock::shutdown() wakes this clock's sleepers; time::request_shutdown() does it for
// every clock in the process (call it from the thread that handles SIGINT/SIGTERM: it locks
// mutexes, so it is not async-signal-safe).
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "time/time_point.hpp"

namespace curvetrack::time {

class Clock {
 public:
  explicit Clock(ClockType type);
  virtual ~Clock();
  Clock(const Clock&) = delete;
  Clock& operator=(const Clock&) = delete;

  ClockType type() const { return type_; }
  // Invalid (is_valid() == false) for a sim clock before its first /clock message.
  virtual TimePoint now() const = 0;
  // Wall clocks are always started; a sim clock after its first set_time.
  virtual bool is_started() const { return true; }

  // Blocks until now() >= t. Returns true when t is reached; false when woken without reaching
  // it: shutdown, or (sim time) the clock jumped backwards — check is_shutdown() to tell.
  // Throws std::invalid_argument for an invalid t or a t of another clock type.
  bool sleep_until(const TimePoint& t);
  // sleep_until(now() + d); an unstarted sim clock is waited for first.
  bool sleep_for(Duration d);
  // Blocks until is_started(); false on shutdown.
  bool wait_until_started();

  // Wakes every sleeper; every later sleep returns false at once. Thread-safe, idempotent.
  void shutdown();
  bool is_shutdown() const;

  // Threads blocked in sleep_until / wait_until_started now, and how many such blocking waits
  // ever began: lets tests (and diagnostics) hand off between threads without sleeping.
  std::size_t sleeper_count() const;
  std::uint64_t sleeps_started() const;

 protected:
  // Called with mutex_ held; waits on cv_ until t, shutdown, or a reason to give up.
  virtual bool wait_until_locked(const TimePoint& t, std::unique_lock<std::mutex>& lock) = 0;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool shutdown_ = false;  // guarded by mutex_
  std::size_t sleepers_ = 0;         // guarded by mutex_
  std::uint64_t sleeps_started_ = 0;  // guarded by mutex_

 private:
  ClockType type_;
};

// std::chrono::steady_clock: monotonic; the clock for control loops and timeouts on wall time.
class SteadyClock final : public Clock {
 public:
  SteadyClock() : Clock(ClockType::Steady) {}
  TimePoint now() const override;

 protected:
  bool wait_until_locked(const TimePoint& t, std::unique_lock<std::mutex>& lock) override;
};

// std::chrono::system_clock: Unix time; may jump when the host's clock is set.
class SystemClock final : public Clock {
 public:
  SystemClock() : Clock(ClockType::System) {}
  TimePoint now() const override;

 protected:
  bool wait_until_locked(const TimePoint& t, std::unique_lock<std::mutex>& lock) override;
};

// Sim time: advances only through set_time (fed from /clock).
class SimClock final : public Clock {
 public:
  // Called with the new time and the previous one (invalid for the first message).
  using AdvanceCallback = std::function<void(const TimePoint& now, const TimePoint& previous)>;

  // Keeps an on_advance callback registered; destroying (or reset()) unregisters it and waits
  // for a running call to return (unless called from inside that callback). May outlive the clock.
  class Subscription {
   public:
    Subscription() = default;
    Subscription(Subscription&& other) noexcept;
    Subscription& operator=(Subscription&& other) noexcept;
    ~Subscription();
    void reset();
    explicit operator bool() const { return id_ != 0; }

   private:
    friend class SimClock;
    struct Registry;
    Subscription(std::weak_ptr<Registry> registry, std::uint64_t id) : registry_(std::move(registry)), id_(id) {}
    std::weak_ptr<Registry> registry_;
    std::uint64_t id_ = 0;
  };

  SimClock();
  ~SimClock() override;

  TimePoint now() const override;
  bool is_started() const override;

  // The /clock input. Wakes sleepers whose time has come, then calls the on_advance callbacks in
  // this thread (serialized, in registration order) when the time changed. A time before the
  // current one is a backward jump (sim reset): sleepers wake with false, jump_count() grows.
  void set_time(std::int64_t nanoseconds);
  void set_time(const TimeMsg& msg) { set_time(from_time_msg(msg)); }

  [[nodiscard]] Subscription on_advance(AdvanceCallback callback);

  std::uint64_t jump_count() const;

 protected:
  bool wait_until_locked(const TimePoint& t, std::unique_lock<std::mutex>& lock) override;

 private:
  std::int64_t ns_ = 0;
  std::atomic<bool> started_{false};  // atomic: is_started() is read with and without mutex_
  std::uint64_t jumps_ = 0;
  std::mutex dispatch_mutex_;  // serializes set_time, so callbacks see times in order
  std::shared_ptr<Subscription::Registry> registry_;
};

// A clock of the given type (Sim: a SimClock to feed from /clock).
std::unique_ptr<Clock> make_clock(ClockType type);

// Process-wide shutdown: shuts down every existing clock, and clocks created afterwards start
// shut down. Thread-safe; not async-signal-safe.
void request_shutdown();
bool shutdown_requested();
// Clears the request (for tests, or a process that restarts its work).
void clear_shutdown_request();

}  // namespace curvetrack::time
