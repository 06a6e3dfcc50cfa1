// The sim's message conversions at the node boundary: IDL samples in, the sim's domain values
// (sim/sim.hpp) out, and back. Pure functions: no DDS entity is created (tested in
// tests/services/sim/test_sim_messages.cpp).
#pragma once

#include <cstdint>

// Before the message headers: included after the Fast DDS headers, Eigen 3.4 fails on the
// Vector2d brace initialisation in path/bspline.hpp.
#include "estimation/vehicle_estimate.hpp"
#include "sim/sim.hpp"

#include "curvetrack_msgs/Airspeed.h"
#include "curvetrack_msgs/Clock.h"
#include "curvetrack_msgs/EpisodeStart.h"
#include "curvetrack_msgs/Gnss.h"
#include "curvetrack_msgs/Imu.h"
#include "curvetrack_msgs/Path.h"
#include "curvetrack_msgs/SimCommand.h"
#include "curvetrack_msgs/SimTruth.h"
#include "curvetrack_msgs/VehicleState.h"

namespace curvetrack::sim {

SimCommandData from_msg(const curvetrack_msgs::msg::SimCommand& m);

curvetrack_msgs::msg::SimTruth truth_msg(const aircraft::TruthState& t, std::int64_t stamp_ns, std::uint64_t step,
                                         std::uint32_t episode, double altitude_command = 0.0, bool crashed = false);
// The perfect state of publish_state: truth, zero covariance, status OK.
estimation::VehicleEstimate perfect_estimate(const aircraft::TruthState& t, std::int64_t stamp_ns);
// That estimate as its message (estimation/vehicle_state_message.hpp).
curvetrack_msgs::msg::VehicleState perfect_state_msg(const aircraft::TruthState& t, std::int64_t stamp_ns);
curvetrack_msgs::msg::EpisodeStart episode_msg(const EpisodeStartData& e);
curvetrack_msgs::msg::Gnss gnss_msg(const aircraft::GnssSample& s);
curvetrack_msgs::msg::Imu imu_msg(const aircraft::ImuSample& s);
curvetrack_msgs::msg::Airspeed airspeed_msg(const aircraft::AirspeedSample& s);
curvetrack_msgs::msg::Clock clock_msg(std::int64_t stamp_ns);
// Sensor stamps are seconds in the sim: to the nearest nanosecond.
std::int64_t seconds_to_stamp_ns(double seconds);

}  // namespace curvetrack::sim
