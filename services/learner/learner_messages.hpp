// The learner's message conversions at the node boundary. Pure functions: no DDS entity is created
// (tested in tests/services/learner).
#pragma once

#include "curvetrack_msgs/IrlSample.h"
#include "learner/flight_sample.hpp"

namespace curvetrack::learner {

// The sample's stamp must be valid (the node checks it first with dds::accept_stamp):
// time::from_idl throws std::invalid_argument on an invalid one.
FlightSample from_msg(const curvetrack_msgs::msg::IrlSample& m);
// The message that carries s (the inverse of from_msg; tests and tools that publish samples).
curvetrack_msgs::msg::IrlSample to_msg(const FlightSample& s);

}  // namespace curvetrack::learner
