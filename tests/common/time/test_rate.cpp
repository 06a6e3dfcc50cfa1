#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "sync.hpp"
#include "time/rate.hpp"

using namespace curvetrack::time;
using namespace std::chrono_literals;

namespace {
constexpr std::int64_t kMs = 1'000'000;

// Runs `while (rate.sleep())` in a thread, recording the boundary each sleep returned for.
struct RateLoop {
  RateLoop(Clock& clock, Duration period) : rate(clock, period)
  {
    thread = std::thread([this] {
      while (rate.sleep()) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          boundaries.push_back((rate.next_wakeup() - rate.period()).nanoseconds());
        }
        wakes.bump();
      }
      stopped = true;
    });
  }
  ~RateLoop()
  {
    if (thread.joinable()) thread.join();
  }
  std::vector<std::int64_t> recorded()
  {
    std::lock_guard<std::mutex> lock(mutex);
    return boundaries;
  }

  Rate rate;
  std::mutex mutex;
  std::vector<std::int64_t> boundaries;
  Counter wakes;
  std::atomic<bool> stopped{false};
  std::thread thread;
};
}  // namespace

TEST(Rate, RejectsBadPeriods)
{
  SteadyClock clock;
  EXPECT_THROW(Rate(clock, 0ns), std::invalid_argument);
  EXPECT_THROW(Rate(clock, -1ms), std::invalid_argument);
  EXPECT_THROW(Rate(clock, 0.0), std::invalid_argument);
  EXPECT_THROW(Rate(clock, std::nan("")), std::invalid_argument);
  EXPECT_EQ(Rate(clock, 50.0).period(), 20ms);
}

TEST(Rate, NextBoundaryUsesFloor)
{
  EXPECT_EQ(next_boundary_after(0, 10), 10);
  EXPECT_EQ(next_boundary_after(9, 10), 10);
  EXPECT_EQ(next_boundary_after(10, 10), 20);
  EXPECT_EQ(next_boundary_after(-1, 10), 0);
  EXPECT_EQ(next_boundary_after(-10, 10), 0);
  EXPECT_EQ(next_boundary_after(-11, 10), -10);
}

// Sets the sim time, then waits until the loop thread is blocked in a sleep begun after it.
static void advance(SimClock& clock, std::int64_t t_ns)
{
  const std::uint64_t since = clock.sleeps_started();
  clock.set_time(t_ns);
  ASSERT_TRUE(wait_for_sleep_after(clock, since));
}

TEST(Rate, SimTimeWakesOnTheGridAndSkipsWhenLate)
{
  SimClock clock;
  RateLoop loop(clock, 10ms);
  ASSERT_TRUE(wait_for_sleep_after(clock, 0));  // waiting for the first /clock
  advance(clock, 3 * kMs);                      // anchors: next boundary 10 ms
  EXPECT_EQ(loop.wakes.count(), 0);
  for (std::int64_t t = 10; t <= 50; t += 10) advance(clock, t * kMs);
  EXPECT_EQ(loop.wakes.count(), 5);
  advance(clock, 85 * kMs);  // 60 due, 70 missed, 80 due at once; then blocked until 90
  EXPECT_EQ(loop.wakes.count(), 7);
  advance(clock, 90 * kMs);
  EXPECT_EQ(loop.wakes.count(), 8);
  clock.shutdown();
  loop.thread.join();
  EXPECT_TRUE(loop.stopped);
  EXPECT_EQ(loop.recorded(), (std::vector<std::int64_t>{10 * kMs, 20 * kMs, 30 * kMs, 40 * kMs, 50 * kMs, 60 * kMs,
                                                        80 * kMs, 90 * kMs}));
  EXPECT_EQ(loop.rate.overruns(), 1u);
}

TEST(Rate, SimTimeBackwardJumpReanchors)
{
  SimClock clock;
  clock.set_time(50 * kMs);
  RateLoop loop(clock, 10ms);
  ASSERT_TRUE(wait_for_sleep_after(clock, 0));  // blocked until 60 ms
  advance(clock, 5 * kMs);                      // sim reset: re-anchored, blocked until 10 ms
  EXPECT_EQ(loop.wakes.count(), 0);
  advance(clock, 10 * kMs);
  EXPECT_EQ(loop.wakes.count(), 1);
  clock.shutdown();
  loop.thread.join();
  EXPECT_EQ(loop.recorded(), (std::vector<std::int64_t>{10 * kMs}));
}

TEST(Rate, ShutdownStopsAWaitingLoop)
{
  SimClock clock;  // never started: the loop waits for /clock
  RateLoop loop(clock, 10ms);
  ASSERT_TRUE(wait_for_sleepers(clock, 1));
  clock.shutdown();
  loop.thread.join();
  EXPECT_TRUE(loop.stopped);
  EXPECT_TRUE(loop.recorded().empty());
}

TEST(Rate, SteadyClockWakesAtOrAfterEachGridBoundary)
{
  SteadyClock clock;
  Rate rate(clock, 1ms);
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(rate.sleep());
    const TimePoint boundary = rate.next_wakeup() - rate.period();
    EXPECT_EQ(boundary.nanoseconds() % (1 * kMs), 0);
    EXPECT_GE(clock.now(), boundary);
  }
  rate.reset();
  EXPECT_FALSE(rate.next_wakeup().is_valid());
}
