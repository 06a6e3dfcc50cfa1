// The one planar pose of the project: where a vehicle is and where it points, in the local ENU
// frame. The kinematic model, the Frenet error, the lag lead, the sims' resets and the closed
// loops all use this type (a reset adds altitude and airspeed: aircraft::ResetState).
#pragma once

namespace curvetrack {

struct PlanarPose {
  double x = 0.0;    // east [m]
  double y = 0.0;    // north [m]
  double psi = 0.0;  // heading from +x (east), counter-clockwise [rad]
};

}  // namespace curvetrack
