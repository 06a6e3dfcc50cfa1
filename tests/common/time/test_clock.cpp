#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "sync.hpp"
#include "time/clock.hpp"

using namespace curvetrack::time;
using namespace std::chrono_literals;

TEST(SteadyClock, MonotoneAndValid)
{
  SteadyClock clock;
  EXPECT_EQ(clock.type(), ClockType::Steady);
  EXPECT_TRUE(clock.is_started());
  TimePoint previous = clock.now();
  for (int i = 0; i < 10000; ++i) {
    const TimePoint t = clock.now();
    ASSERT_TRUE(t.is_valid());
    ASSERT_EQ(t.clock_type(), ClockType::Steady);
    ASSERT_GE(t.nanoseconds(), previous.nanoseconds());
    previous = t;
  }
}

TEST(SystemClock, ReadsUnixTime)
{
  SystemClock clock;
  const auto before = std::chrono::duration_cast<Duration>(std::chrono::system_clock::now().time_since_epoch()).count();
  const TimePoint t = clock.now();
  const auto after = std::chrono::duration_cast<Duration>(std::chrono::system_clock::now().time_since_epoch()).count();
  EXPECT_EQ(t.clock_type(), ClockType::System);
  EXPECT_LE(before, t.nanoseconds());
  EXPECT_LE(t.nanoseconds(), after);
}

TEST(WallClocks, SleepUntilPastReturnsAtOnceAndFutureIsReached)
{
  SteadyClock steady;
  EXPECT_TRUE(steady.sleep_until(steady.now() - 1s));
  const TimePoint target = steady.now() + 1ms;
  EXPECT_TRUE(steady.sleep_until(target));
  EXPECT_GE(steady.now(), target);
  SystemClock system;
  const TimePoint sys_target = system.now() + 1ms;
  EXPECT_TRUE(system.sleep_until(sys_target));
  EXPECT_GE(system.now(), sys_target);
  EXPECT_TRUE(system.sleep_for(1us));
}

TEST(WallClocks, SleepUntilRejectsOtherClockOrInvalid)
{
  SteadyClock steady;
  EXPECT_THROW(steady.sleep_until(TimePoint(0, ClockType::Sim)), std::invalid_argument);
  EXPECT_THROW(steady.sleep_until(TimePoint()), std::invalid_argument);
  SimClock sim;
  EXPECT_THROW(sim.sleep_until(TimePoint(0, ClockType::Steady)), std::invalid_argument);
}

TEST(WallClocks, ShutdownWakesALongSleep)
{
  SteadyClock clock;
  std::atomic<int> result{-1};
  std::thread sleeper([&] { result = clock.sleep_until(clock.now() + 1h) ? 1 : 0; });
  ASSERT_TRUE(wait_for_sleepers(clock, 1));
  clock.shutdown();
  sleeper.join();
  EXPECT_EQ(result, 0);
  EXPECT_TRUE(clock.is_shutdown());
  EXPECT_FALSE(clock.sleep_until(clock.now() - 1s));  // even a past time: shut down is shut down
  EXPECT_FALSE(clock.sleep_for(0ns));
}

TEST(SimClock, NotStartedUntilFirstSetTime)
{
  SimClock clock;
  EXPECT_EQ(clock.type(), ClockType::Sim);
  EXPECT_FALSE(clock.is_started());
  EXPECT_FALSE(clock.now().is_valid());
  EXPECT_EQ(clock.now().clock_type(), ClockType::Sim);
  clock.set_time(0);
  EXPECT_TRUE(clock.is_started());
  EXPECT_TRUE(clock.now().is_valid());
  EXPECT_EQ(clock.now().nanoseconds(), 0);
}

TEST(SimClock, AdvancesOnlyThroughSetTime)
{
  SimClock clock;
  clock.set_time(TimeMsg{2, 500});
  const TimePoint a = clock.now();
  EXPECT_EQ(a.nanoseconds(), 2'000'000'500);
  SteadyClock wall;
  const TimePoint wall_target = wall.now() + 2ms;
  wall.sleep_until(wall_target);  // wall time passes ...
  EXPECT_EQ(clock.now(), a);      // ... sim time does not
  clock.set_time(3'000'000'000);
  EXPECT_EQ(clock.now().nanoseconds(), 3'000'000'000);
  EXPECT_EQ(clock.jump_count(), 0u);
  clock.set_time(1'000'000'000);  // sim reset
  EXPECT_EQ(clock.now().nanoseconds(), 1'000'000'000);
  EXPECT_EQ(clock.jump_count(), 1u);
}

TEST(SimClock, SleepUntilWakesWhenAnotherThreadSetsTheTime)
{
  SimClock clock;
  std::atomic<int> result{-1};
  std::atomic<std::int64_t> woke_at{-1};
  std::thread sleeper([&] {
    result = clock.sleep_until(TimePoint(100, ClockType::Sim)) ? 1 : 0;
    woke_at = clock.now().nanoseconds();
  });
  ASSERT_TRUE(wait_for_sleepers(clock, 1));
  clock.set_time(50);  // not yet
  clock.set_time(99);
  EXPECT_EQ(clock.sleeper_count(), 1u);
  clock.set_time(100);
  sleeper.join();
  EXPECT_EQ(result, 1);
  EXPECT_EQ(woke_at, 100);
}

TEST(SimClock, SleepBeforeTargetReturnsFalseOnShutdown)
{
  SimClock clock;
  std::atomic<int> result{-1};
  std::thread sleeper([&] { result = clock.sleep_until(TimePoint(100, ClockType::Sim)) ? 1 : 0; });
  ASSERT_TRUE(wait_for_sleepers(clock, 1));
  clock.set_time(50);  // a sleeper woken early by this would report true below
  clock.shutdown();
  sleeper.join();
  EXPECT_EQ(result, 0);
}

TEST(SimClock, BackwardJumpWakesSleepersWithFalse)
{
  SimClock clock;
  clock.set_time(50);
  std::atomic<int> result{-1};
  std::thread sleeper([&] { result = clock.sleep_until(TimePoint(100, ClockType::Sim)) ? 1 : 0; });
  ASSERT_TRUE(wait_for_sleepers(clock, 1));
  clock.set_time(10);
  sleeper.join();
  EXPECT_EQ(result, 0);
  EXPECT_FALSE(clock.is_shutdown());
}

TEST(SimClock, WaitUntilStartedAndSleepFor)
{
  SimClock clock;
  std::atomic<int> started{-1};
  std::atomic<int> slept{-1};
  std::thread waiter([&] {
    started = clock.wait_until_started() ? 1 : 0;
    slept = clock.sleep_for(10ns) ? 1 : 0;  // 10 ns after the time it saw
  });
  ASSERT_TRUE(wait_for_sleepers(clock, 1));
  EXPECT_EQ(started, -1);
  clock.set_time(1000);
  while (started.load() != 1) std::this_thread::yield();
  ASSERT_TRUE(wait_for_sleepers(clock, 1));  // now in sleep_for, which read 1000
  clock.set_time(1010);
  waiter.join();
  EXPECT_EQ(slept, 1);

  SimClock never;
  std::thread stuck([&] { started = never.wait_until_started() ? 1 : 0; });
  ASSERT_TRUE(wait_for_sleepers(never, 1));
  never.shutdown();
  stuck.join();
  EXPECT_EQ(started, 0);
}

TEST(SimClock, OnAdvanceSeesEachNewTimeWithPrevious)
{
  SimClock clock;
  std::vector<std::pair<std::int64_t, std::int64_t>> seen;  // (now, previous or -1)
  auto sub = clock.on_advance([&](const TimePoint& now, const TimePoint& prev) {
    seen.emplace_back(now.nanoseconds(), prev.is_valid() ? prev.nanoseconds() : -1);
  });
  EXPECT_TRUE(static_cast<bool>(sub));
  clock.set_time(0);
  clock.set_time(10);
  clock.set_time(10);  // same time: not an advance
  clock.set_time(5);   // backward jump: reported
  sub.reset();
  clock.set_time(20);  // unsubscribed
  EXPECT_EQ(seen, (std::vector<std::pair<std::int64_t, std::int64_t>>{{0, -1}, {10, 0}, {5, 10}}));
}

TEST(SimClock, SubscriptionCanBeDroppedInsideItsCallbackAndOutliveTheClock)
{
  SimClock::Subscription outliving;
  int calls = 0;
  {
    SimClock clock;
    SimClock::Subscription self;
    self = clock.on_advance([&](const TimePoint&, const TimePoint&) {
      ++calls;
      self.reset();  // must not deadlock
    });
    outliving = clock.on_advance([](const TimePoint&, const TimePoint&) {});
    clock.set_time(1);
    clock.set_time(2);
  }
  EXPECT_EQ(calls, 1);
  outliving.reset();  // the clock is gone: harmless
}

TEST(SimClock, UnsubscribeFromAnotherThreadWaitsForRunningCallback)
{
  SimClock clock;
  Counter entered;
  std::mutex gate;
  std::unique_lock<std::mutex> hold(gate);
  std::atomic<bool> callback_done{false};
  auto sub = clock.on_advance([&](const TimePoint&, const TimePoint&) {
    entered.bump();
    std::lock_guard<std::mutex> wait(gate);  // blocks until the test opens the gate
    callback_done = true;
  });
  std::thread feeder([&] { clock.set_time(1); });
  ASSERT_TRUE(entered.wait_for(1));
  std::atomic<bool> unsubscribed{false};
  std::thread remover([&] {
    sub.reset();
    unsubscribed = true;
    EXPECT_TRUE(callback_done.load());  // reset returned only after the callback finished
  });
  hold.unlock();
  remover.join();
  feeder.join();
  EXPECT_TRUE(unsubscribed);
}

TEST(GlobalShutdown, WakesEveryClockAndLaterClocksStartShutDown)
{
  SimClock sim;
  SteadyClock steady;
  std::atomic<int> sim_result{-1};
  std::atomic<int> steady_result{-1};
  std::thread a([&] { sim_result = sim.sleep_until(TimePoint(1, ClockType::Sim)) ? 1 : 0; });
  std::thread b([&] { steady_result = steady.sleep_until(steady.now() + 1h) ? 1 : 0; });
  ASSERT_TRUE(wait_for_sleepers(sim, 1));
  ASSERT_TRUE(wait_for_sleepers(steady, 1));
  EXPECT_FALSE(shutdown_requested());
  request_shutdown();
  a.join();
  b.join();
  EXPECT_EQ(sim_result, 0);
  EXPECT_EQ(steady_result, 0);
  EXPECT_TRUE(shutdown_requested());
  auto late = make_clock(ClockType::System);
  EXPECT_TRUE(late->is_shutdown());
  clear_shutdown_request();
  EXPECT_FALSE(make_clock(ClockType::Steady)->is_shutdown());
}

TEST(MakeClock, EachType)
{
  EXPECT_EQ(make_clock(ClockType::Steady)->type(), ClockType::Steady);
  EXPECT_EQ(make_clock(ClockType::System)->type(), ClockType::System);
  auto sim = make_clock(ClockType::Sim);
  EXPECT_EQ(sim->type(), ClockType::Sim);
  EXPECT_NE(dynamic_cast<SimClock*>(sim.get()), nullptr);
}
