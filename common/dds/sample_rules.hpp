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
#include <optional>
#include <string>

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

}  // namespace curvetrack::dds
