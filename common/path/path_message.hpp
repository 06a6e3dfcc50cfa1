// The path a mission/path message describes (idl/Path.idl: control points and closed), built once
// by this one function for every service that flies, simulates or trains on it.
#pragma once

// Eigen (through the path) before the message headers (see services/sim/sim_messages.hpp).
#include "path/path.hpp"

#include "curvetrack_msgs/Path.h"

namespace curvetrack::path {

// Throws std::invalid_argument with the B-spline's reason (too few or repeated control points).
Path path_from_msg(const curvetrack_msgs::msg::Path& m);

}  // namespace curvetrack::path
