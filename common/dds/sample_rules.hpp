// The rules every received sample of the contract must pass before a service sees it: numbers of
// plausible magnitude, codes the IDL defines, sequences and strings of bounded size.
// A sample that breaks one is dropped by the subscription's guard (dds::Subscription) and counted
// as rejected on its topic (rejected_samples:<topic> in the service's diagnostics), with the
// field and the rule logged once. The limits are far outside anything a flight produces and far
// inside what breaks arithmetic (1e300 squared is inf): what passes can be computed with.
// Non-finite numbers (NaN, inf) are refused in every field, and so are unusable stamps
// (time::stamp_problem) in every Time field; the services' own checks (dds::accept_stamp, ...)
// stay for what they refuse beyond these rules.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "curvetrack_msgs/Airspeed.h"
#include "curvetrack_msgs/Clock.h"
#include "curvetrack_msgs/ControlCommand.h"
#include "curvetrack_msgs/Diagnostics.h"
#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/Gnss.h"
#include "curvetrack_msgs/Imu.h"
#include "curvetrack_msgs/IrlSample.h"
#include "curvetrack_msgs/LearnerStatus.h"
#include "curvetrack_msgs/MissionRequest.h"
#include "curvetrack_msgs/Path.h"
#include "curvetrack_msgs/Policy.h"
#include "curvetrack_msgs/SimCommand.h"
#include "curvetrack_msgs/SimTruth.h"
#include "curvetrack_msgs/TrackingStatus.h"
#include "curvetrack_msgs/VehicleState.h"

namespace curvetrack::dds {

namespace sample_limits {
constexpr double kCoordinate = 1e7;           // positions, arc lengths, tracking errors [m] (10 000 km)
constexpr double kSpeed = 1e4;                // airspeeds, velocities, wind, speed commands [m/s]
constexpr double kAngle = 1e4;                // angles [rad] (producers wrap them to (-pi, pi])
constexpr double kRate = 1e4;                 // heading rates and their commands [rad/s]
constexpr double kCurvature = 1e4;            // [1/m]
constexpr double kMagnitude = 1e12;           // any other number (costs, covariances, weights, ...)
constexpr std::size_t kPathPoints = 10000;    // Path.control_points, MissionRequest.waypoints
constexpr std::size_t kPathSamples = 100000;  // Path.samples
constexpr std::size_t kPolicySize = 10000;    // Policy.weights, Policy.basis_params
constexpr std::size_t kCounters = 10000;      // Diagnostics.counters
constexpr std::size_t kStringLength = 4096;   // every string [bytes]
constexpr std::int64_t kStampAhead = 3600LL * 1000000000LL;  // a stamp beyond the system clock [ns] (1 h)
}  // namespace sample_limits

// The first rule a sample breaks: the field ("control_points[3].x") and why.
struct SampleProblem {
  std::string field;
  std::string why;
};

std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::Airspeed& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::Clock& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::ControlCommand& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::Diagnostics& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::EpisodeStart& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::Gnss& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::Imu& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::IrlSample& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::LearnerStatus& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::MissionRequest& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::Path& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::Policy& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::SimCommand& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::SimTruth& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::TrackingStatus& m);
std::optional<SampleProblem> sample_problem(const curvetrack_msgs::msg::VehicleState& m);

// Stamps far in the future: a Time field of m (header.stamp, ControlCommand.state_stamp,
// Clock.clock) more than kStampAhead beyond now_ns, the system clock (ns since the epoch). Call it
// on a sample that passed sample_problem (its stamps are usable).
//
// Why here and against the system clock. The rules above judge a sample alone; a stamp in the
// future needs a clock, so the subscription's guard (dds::Subscription), which applies the rules,
// also applies this one, with the system clock read for each sample. It is not the service's own
// clock (service::ServiceClock: steady time, or sim time from /clock) because the writers of one
// topic stamp in their own time bases, and the receiver cannot tell which: the lockstep loop in
// sim time, the planner and the tools in steady time, a ROS 2 node in system time. Sim time
// starts at 0 and steady time at boot, both behind the system clock, so a stamp more than an hour
// beyond the system clock is in the future of every time base, whoever wrote it (an hour leaves
// room for hosts whose clocks disagree). A stamp ahead only in its own time base (a state stamped
// 100 s ahead of the sim) needs the topic's time base, which the topic contract does not say yet.
std::optional<SampleProblem> stamp_ahead_problem(const char* field, const builtin_interfaces::msg::Time& t,
                                                 std::int64_t now_ns);
std::int64_t system_now_ns();

namespace detail {
template <class Msg, class = void>
struct HasHeader : std::false_type {};
template <class Msg>
struct HasHeader<Msg, std::void_t<decltype(std::declval<const Msg&>().header().stamp())>> : std::true_type {};
}  // namespace detail

template <class Msg>
std::optional<SampleProblem> future_stamp_problem(const Msg& m, std::int64_t now_ns)
{
  namespace msg = curvetrack_msgs::msg;
  if constexpr (detail::HasHeader<Msg>::value) {
    if (std::optional<SampleProblem> p = stamp_ahead_problem("header.stamp", m.header().stamp(), now_ns)) return p;
  }
  if constexpr (std::is_same_v<Msg, msg::ControlCommand>)
    return stamp_ahead_problem("state_stamp", m.state_stamp(), now_ns);
  if constexpr (std::is_same_v<Msg, msg::Clock>) return stamp_ahead_problem("clock", m.clock(), now_ns);
  return std::nullopt;
}

}  // namespace curvetrack::dds
