// The estimator's message conversions at the node boundary: sensor samples in as the EKF's
// measurements (the estimate goes out through estimation/vehicle_state_message.hpp). Pure functions: no DDS entity is
// created (the offline flight loop uses them without a node; tested in tests/services/estimator).
#pragma once

#include <cstdint>

#include "curvetrack_msgs/Airspeed.h"
#include "curvetrack_msgs/Gnss.h"
#include "curvetrack_msgs/Imu.h"
#include "estimator/estimator.hpp"

namespace curvetrack::estimator {

// A header stamp in seconds. The stamp must be valid (the node checks it first with
// dds::accept_stamp): time::from_idl throws on an invalid one.
double stamp_seconds(const builtin_interfaces::msg::Time& t);
estimation::GnssMeasurement from_msg(const curvetrack_msgs::msg::Gnss& m);
estimation::ImuMeasurement from_msg(const curvetrack_msgs::msg::Imu& m);
estimation::AirspeedMeasurement from_msg(const curvetrack_msgs::msg::Airspeed& m);

}  // namespace curvetrack::estimator
