// Test hand-offs without sleeping: wait for a condition another thread makes true.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "time/clock.hpp"

// Yields until `clock` has `n` blocked sleepers. The 10 s limit only keeps a broken
// implementation from hanging the test run; it is never reached when things work.
inline bool wait_for_sleepers(const curvetrack::time::Clock& clock, std::size_t n)
{
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (clock.sleeper_count() != n) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::yield();
  }
  return true;
}

// Yields until a blocking sleep that began after `since` (a sleeps_started() value) is blocked:
// with one sleeping thread, that thread has seen everything done before `since` was read.
inline bool wait_for_sleep_after(const curvetrack::time::Clock& clock, std::uint64_t since)
{
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!(clock.sleeps_started() > since && clock.sleeper_count() > 0)) {
    if (std::chrono::steady_clock::now() > give_up) return false;
    std::this_thread::yield();
  }
  return true;
}

// A counter one thread bumps and another waits on.
class Counter {
 public:
  void bump()
  {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++count_;
    }
    cv_.notify_all();
  }
  bool wait_for(int n)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, std::chrono::seconds(10), [&] { return count_ >= n; });
  }
  int count() const
  {
    std::lock_guard<std::mutex> lock(mutex_);
    return count_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  int count_ = 0;
};
