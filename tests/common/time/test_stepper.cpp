#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "sync.hpp"
#include "time/stepper.hpp"

using namespace curvetrack::time;
using namespace std::chrono_literals;

namespace {
constexpr std::int64_t kMs = 1'000'000;

struct Recorder {
  std::vector<std::int64_t> steps;
  Stepper::StepFunction fn()
  {
    return [this](const TimePoint& b) { steps.push_back(b.nanoseconds() / kMs); };
  }
};
}  // namespace

TEST(Stepper, OneStepPerBoundaryCrossed)
{
  SimClock clock;
  Recorder r;
  Stepper stepper(clock, 10ms, r.fn());
  clock.set_time(0);         // first /clock: step at 0
  clock.set_time(5 * kMs);   // no boundary
  clock.set_time(10 * kMs);  // 10
  clock.set_time(20 * kMs);  // 20
  clock.set_time(35 * kMs);  // 30
  clock.set_time(35 * kMs);  // same time
  clock.set_time(62 * kMs);  // 40, 50, 60
  EXPECT_EQ(r.steps, (std::vector<std::int64_t>{0, 10, 20, 30, 40, 50, 60}));
  EXPECT_EQ(stepper.steps(), 7u);
  EXPECT_EQ(stepper.skipped(), 0u);
}

TEST(Stepper, FirstTimeOffGridStepsAtLatestBoundaryAndBackwardJumpRestarts)
{
  SimClock clock;
  Recorder r;
  Stepper stepper(clock, 10ms, r.fn());
  clock.set_time(27 * kMs);  // 20
  clock.set_time(31 * kMs);  // 30
  clock.set_time(12 * kMs);  // reset: 10
  clock.set_time(20 * kMs);  // 20
  EXPECT_EQ(r.steps, (std::vector<std::int64_t>{20, 30, 10, 20}));
}

TEST(Stepper, OnARunningClockStartsWithTheNextBoundary)
{
  SimClock clock;
  clock.set_time(40 * kMs);
  Recorder r;
  Stepper stepper(clock, 10ms, r.fn());
  clock.set_time(45 * kMs);
  clock.set_time(50 * kMs);
  EXPECT_EQ(r.steps, (std::vector<std::int64_t>{50}));
}

TEST(Stepper, LargeJumpStepsOnceAndCountsSkipped)
{
  SimClock clock;
  Recorder r;
  Stepper stepper(clock, 10ms, r.fn(), 5);
  clock.set_time(0);
  clock.set_time(1000 * kMs);  // 100 boundaries > 5
  clock.set_time(1030 * kMs);  // 3 boundaries <= 5: all stepped
  EXPECT_EQ(r.steps, (std::vector<std::int64_t>{0, 1000, 1010, 1020, 1030}));
  EXPECT_EQ(stepper.skipped(), 99u);
}

TEST(Stepper, StopsWhenDestroyedAndRejectsBadArguments)
{
  SimClock clock;
  Recorder r;
  {
    Stepper stepper(clock, 10ms, r.fn());
    clock.set_time(0);
  }
  clock.set_time(10 * kMs);
  EXPECT_EQ(r.steps, (std::vector<std::int64_t>{0}));
  EXPECT_THROW(Stepper(clock, 0ms, r.fn()), std::invalid_argument);
  EXPECT_THROW(Stepper(clock, 10ms, nullptr), std::invalid_argument);
  EXPECT_THROW(Stepper(clock, 10ms, r.fn(), 0), std::invalid_argument);
}

TEST(Stepper, StepsRunInTheThreadFeedingClock)
{
  SimClock clock;
  std::thread::id step_thread;
  Stepper stepper(clock, 10ms, [&](const TimePoint&) { step_thread = std::this_thread::get_id(); });
  std::thread feeder([&] { clock.set_time(0); });
  const std::thread::id feeder_id = feeder.get_id();
  feeder.join();
  EXPECT_EQ(step_thread, feeder_id);
}
