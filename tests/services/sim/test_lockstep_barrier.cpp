// The lockstep barrier (services/sim/lockstep_barrier.hpp): when a step is released, what it flies,
// which replies count, how timeouts are counted. Time is given, never waited for.
#include <gtest/gtest.h>

#include <chrono>
#include <utility>
#include <vector>

#include "sim/lockstep_barrier.hpp"

using curvetrack::sim::LockstepBarrier;
using Reply = LockstepBarrier::Reply;
using Verdict = LockstepBarrier::Verdict;
using namespace std::chrono_literals;

namespace {

constexpr auto kTimeout = std::chrono::duration_cast<LockstepBarrier::Clock::duration>(1s);
const LockstepBarrier::Clock::time_point t0{};  // any origin: the barrier only compares

std::vector<LockstepBarrier::Expectation> every_vehicle(std::size_t n, std::uint32_t episode = 1)
{
  return std::vector<LockstepBarrier::Expectation>(n, {true, episode});
}

}  // namespace

TEST(LockstepBarrier, AStepIsReleasedOnlyOnceEveryAwaitedCommandCameAndItsOutputsAreOut)
{
  LockstepBarrier b(3, kTimeout);
  b.restart_timeout(t0);
  b.open(20'000'000, every_vehicle(3));
  EXPECT_TRUE(b.is_open());
  EXPECT_FALSE(b.delivered());  // nobody answered yet
  EXPECT_EQ(b.offer(2, 20'000'000, 1, 19.0, 0.02), Reply::kAccepted);
  EXPECT_EQ(b.offer(0, 20'000'000, 1, 18.0, 0.00), Reply::kAccepted);
  EXPECT_FALSE(b.releasable());
  EXPECT_EQ(b.poll(t0 + 500ms, false), Verdict::kWait);
  EXPECT_EQ(b.missing(), std::vector<std::size_t>{1});
  EXPECT_EQ(b.offer(1, 20'000'000, 1, 17.0, -0.01), Reply::kLast);
  EXPECT_TRUE(b.releasable());
  const auto commands = b.claim();
  ASSERT_EQ(commands.size(), 3u);
  EXPECT_EQ(commands[0], std::make_pair(18.0, 0.00));
  EXPECT_EQ(commands[1], std::make_pair(17.0, -0.01));
  EXPECT_EQ(commands[2], std::make_pair(19.0, 0.02));
  EXPECT_FALSE(b.is_open());
  EXPECT_EQ(b.timeouts(0) + b.timeouts(1) + b.timeouts(2), 0u);
  EXPECT_EQ(b.ignored(0) + b.ignored(1) + b.ignored(2), 0u);
}

TEST(LockstepBarrier, CommandsThatComeWhileTheOutputsGoOutReleaseTheStepOnceDelivered)
{
  LockstepBarrier b(2, kTimeout);
  b.open(0, every_vehicle(2));
  EXPECT_EQ(b.offer(0, 0, 1, 18.0, 0.0), Reply::kAccepted);
  EXPECT_EQ(b.offer(1, 0, 1, 18.5, 0.0), Reply::kLastWhileDelivering);
  EXPECT_FALSE(b.releasable());                        // still delivering: nobody releases it yet
  EXPECT_EQ(b.poll(t0 + 10s, false), Verdict::kWait);  // not even a timeout
  EXPECT_TRUE(b.delivered());
  EXPECT_TRUE(b.releasable());
  EXPECT_EQ(b.poll(t0 + 10s, false), Verdict::kRelease);
  EXPECT_EQ(b.claim()[1], std::make_pair(18.5, 0.0));
  EXPECT_EQ(b.timeouts(0) + b.timeouts(1), 0u);
}

TEST(LockstepBarrier, AStepThatAwaitsNobodyIsReleasedAsSoonAsDelivered)
{
  LockstepBarrier b(2, kTimeout);
  b.restart_timeout(t0);
  b.open(40'000'000, {{false, 1}, {false, 3}});  // both paused or crashed
  EXPECT_EQ(b.poll(t0, false), Verdict::kWait);  // outputs not out yet
  EXPECT_TRUE(b.delivered());
  EXPECT_EQ(b.poll(t0, false), Verdict::kRelease);
  const auto commands = b.claim();
  EXPECT_FALSE(commands[0]);
  EXPECT_FALSE(commands[1]);
}

TEST(LockstepBarrier, LateDuplicateForeignAndUnawaitedCommandsAreIgnoredAndCounted)
{
  LockstepBarrier b(2, kTimeout);
  b.open(0, every_vehicle(2));
  b.delivered();
  EXPECT_EQ(b.offer(0, 0, 1, 18.0, 0.0), Reply::kAccepted);
  EXPECT_EQ(b.offer(1, 0, 1, 18.0, 0.0), Reply::kLast);
  b.claim();
  // Between steps: a reply to the closed step.
  EXPECT_EQ(b.offer(0, 0, 1, 30.0, 0.3), Reply::kIgnored);

  b.open(20'000'000, {{true, 2}, {false, 1}});  // vehicle 0 in a new episode, vehicle 1 paused
  b.delivered();
  EXPECT_EQ(b.offer(0, 0, 2, 30.0, 0.3), Reply::kIgnored);           // late: the previous step's stamp
  EXPECT_EQ(b.offer(0, 20'000'000, 1, 30.0, 0.3), Reply::kIgnored);  // the old episode
  EXPECT_EQ(b.offer(0, 40'000'000, 2, 30.0, 0.3), Reply::kIgnored);  // a stamp not opened yet
  EXPECT_EQ(b.offer(1, 20'000'000, 1, 30.0, 0.3), Reply::kIgnored);  // not awaited (paused)
  EXPECT_FALSE(b.releasable());
  EXPECT_EQ(b.offer(0, 20'000'000, 2, 19.0, 0.1), Reply::kLast);
  EXPECT_EQ(b.offer(0, 20'000'000, 2, 30.0, 0.3), Reply::kIgnored);  // a duplicate does not overwrite
  const auto commands = b.claim();
  EXPECT_EQ(commands[0], std::make_pair(19.0, 0.1));
  EXPECT_FALSE(commands[1]);  // keeps its last command
  EXPECT_EQ(b.ignored(0), 5u);
  EXPECT_EQ(b.ignored(1), 1u);
  EXPECT_EQ(b.timeouts(0) + b.timeouts(1), 0u);
}

TEST(LockstepBarrier, ATimeoutReleasesTheStepAndCountsEachSilentVehicleOnce)
{
  LockstepBarrier b(3, kTimeout);
  b.open(60'000'000, every_vehicle(3));
  b.delivered();
  b.restart_timeout(t0);
  EXPECT_EQ(b.offer(1, 60'000'000, 1, 18.0, 0.0), Reply::kAccepted);
  EXPECT_EQ(b.poll(t0 + kTimeout - 1ns, false), Verdict::kWait);
  EXPECT_EQ(b.timeouts(0), 0u);
  EXPECT_EQ(b.poll(t0 + kTimeout, false), Verdict::kReleaseTimedOut);
  EXPECT_EQ(b.missing(), (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(b.stamp_ns(), 60'000'000);
  const auto commands = b.claim();
  EXPECT_FALSE(commands[0]);  // keeps its last command
  EXPECT_EQ(commands[1], std::make_pair(18.0, 0.0));
  EXPECT_FALSE(commands[2]);
  EXPECT_EQ(b.timeouts(0), 1u);
  EXPECT_EQ(b.timeouts(1), 0u);
  EXPECT_EQ(b.timeouts(2), 1u);
  // The silent vehicle's late reply to the released step changes nothing.
  EXPECT_EQ(b.offer(0, 60'000'000, 1, 18.0, 0.0), Reply::kIgnored);
  EXPECT_EQ(b.ignored(0), 1u);
}

TEST(LockstepBarrier, TheTimeoutRunsFromTheLastRestartOrFromWhenANewStepWasSeen)
{
  LockstepBarrier b(1, kTimeout);
  b.open(0, every_vehicle(1));
  b.delivered();
  b.restart_timeout(t0);
  // A callback released that step and opened the next: the main thread sees it only at t0 + 5 s.
  ASSERT_EQ(b.offer(0, 0, 1, 18.0, 0.0), Reply::kLast);
  b.claim();
  b.open(20'000'000, every_vehicle(1));
  b.delivered();
  EXPECT_EQ(b.poll(t0 + 5s, false), Verdict::kWait);  // not t0's deadline: the new step's own
  EXPECT_EQ(b.poll(t0 + 5s + kTimeout - 1ns, false), Verdict::kWait);
  EXPECT_EQ(b.timeouts(0), 0u);
  // A throttled delivery restarts it too.
  b.restart_timeout(t0 + 5s + kTimeout - 1ns);
  EXPECT_EQ(b.poll(t0 + 5s + kTimeout, false), Verdict::kWait);
  EXPECT_EQ(b.poll(t0 + 5s + 2 * kTimeout - 1ns, false), Verdict::kReleaseTimedOut);
  EXPECT_EQ(b.timeouts(0), 1u);
}

TEST(LockstepBarrier, NoTimeoutWhileTheOutputsAreStillGoingOut)
{
  LockstepBarrier b(1, kTimeout);
  b.open(0, every_vehicle(1));
  b.restart_timeout(t0);
  EXPECT_EQ(b.poll(t0 + 100s, false), Verdict::kWait);
  EXPECT_EQ(b.timeouts(0), 0u);
  b.delivered();
  EXPECT_EQ(b.poll(t0 + 100s, false), Verdict::kReleaseTimedOut);
  EXPECT_EQ(b.timeouts(0), 1u);
}

TEST(LockstepBarrier, StoppingReleasesTheOpenStepWithoutCountingATimeout)
{
  LockstepBarrier b(2, kTimeout);
  b.restart_timeout(t0);
  b.open(0, every_vehicle(2));
  b.delivered();
  EXPECT_EQ(b.poll(t0, true), Verdict::kRelease);
  EXPECT_EQ(b.poll(t0 + 10s, true), Verdict::kRelease);
  b.claim();
  EXPECT_EQ(b.timeouts(0) + b.timeouts(1), 0u);
  b.finish();
  EXPECT_TRUE(b.finished());
  EXPECT_FALSE(b.is_open());
  EXPECT_EQ(b.poll(t0 + 10s, false), Verdict::kWait);
  EXPECT_EQ(b.offer(0, 0, 1, 18.0, 0.0), Reply::kIgnored);
}

TEST(LockstepBarrier, TheCommandsOfAStepDoNotDependOnTheOrderOfTheReplies)
{
  const std::vector<std::pair<double, double>> replies{{18.0, 0.01}, {19.0, -0.02}, {20.0, 0.03}, {17.5, 0.0}};
  auto fly = [&](const std::vector<std::size_t>& order, bool deliver_first) {
    LockstepBarrier b(replies.size(), kTimeout);
    std::vector<LockstepBarrier::StepCommands> flown;
    for (std::int64_t step = 0; step < 3; ++step) {
      const std::int64_t stamp = step * 20'000'000;
      b.open(stamp, every_vehicle(replies.size()));
      if (deliver_first) b.delivered();
      Reply last = Reply::kIgnored;
      for (const std::size_t v : order) {
        b.offer(v, stamp - 20'000'000, 1, 99.0, 9.0);  // a stale one in between
        last = b.offer(v, stamp, 1, replies[v].first + static_cast<double>(step), replies[v].second);
      }
      EXPECT_EQ(last, deliver_first ? Reply::kLast : Reply::kLastWhileDelivering);
      if (!deliver_first) {
        EXPECT_TRUE(b.delivered());
      }
      flown.push_back(b.claim());
    }
    return flown;
  };
  const auto a = fly({0, 1, 2, 3}, true);
  EXPECT_EQ(a, fly({3, 1, 0, 2}, true));
  EXPECT_EQ(a, fly({2, 3, 1, 0}, false));
  EXPECT_EQ(a[2][1], std::make_pair(21.0, -0.02));
}

TEST(LockstepBarrier, TheFirstStepWaitsItsOwnTimeoutAndTheNextStepsTheUsualOne)
{
  LockstepBarrier b(1, kTimeout);
  b.set_first_step_timeout(std::chrono::duration_cast<LockstepBarrier::Clock::duration>(10s));
  b.open(0, every_vehicle(1));
  b.restart_timeout(t0);
  EXPECT_FALSE(b.delivered());                        // no command yet
  EXPECT_EQ(b.poll(t0 + 5s, false), Verdict::kWait);  // past lockstep's 1 s, within the first step's 10 s
  EXPECT_EQ(b.poll(t0 + 10s, false), Verdict::kReleaseTimedOut);
  b.claim();
  EXPECT_EQ(b.timeouts(0), 1u);
  const auto t1 = t0 + 10s;
  b.open(20'000'000, every_vehicle(1));
  b.restart_timeout(t1);
  b.delivered();
  EXPECT_EQ(b.poll(t1 + 500ms, false), Verdict::kWait);
  EXPECT_EQ(b.poll(t1 + 1s, false), Verdict::kReleaseTimedOut);  // the second step: 1 s
  EXPECT_EQ(b.timeouts(0), 2u);
}
