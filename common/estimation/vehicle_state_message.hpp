// VehicleEstimate <-> curvetrack_msgs::msg::VehicleState, field for field: the one conversion the
// estimator (out), the controller (in) and the offline flight loop use.
#pragma once

// Eigen (through the estimate) before the message headers, as sim/sim_messages.hpp says why.
#include "estimation/vehicle_estimate.hpp"

#include "curvetrack_msgs/VehicleState.h"

namespace curvetrack::estimation {

curvetrack_msgs::msg::VehicleState to_msg(const VehicleEstimate& e);
// The message must have passed dds/sample_rules.hpp (a usable stamp, a known status): throws
// std::invalid_argument for an invalid stamp, std::out_of_range for an unknown status.
VehicleEstimate from_msg(const curvetrack_msgs::msg::VehicleState& m);

}  // namespace curvetrack::estimation
