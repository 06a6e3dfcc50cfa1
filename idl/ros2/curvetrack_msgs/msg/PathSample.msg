# PathSample, a part of idl/Path.idl (tests/idl/ros2_interfaces.py checks it).

float64 s      # arc length from the path start [m]
float64 x      # east [m]
float64 y      # north [m]
float64 psi    # tangent heading, from +x counter-clockwise [rad]
float64 kappa  # signed curvature, + = turning left [1/m]
